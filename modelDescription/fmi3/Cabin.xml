<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Cabin" instantiationToken="{f5fa7076-a1ef-caa0-9cf9-529e2e22c6ef}" description="Cab on elastomer mounts over the machine frame, carrying the seat" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Cabin" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, failed steps"/>
    <Category name="logCalls" description="Every FMI call, for tracing (verbose)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="16" description="Simulation time [s]" causality="independent" variability="continuous"/>
    <Float64 name="q_f" valueReference="0" description="Machine frame displacement under the mounts" causality="input" variability="continuous" unit="m" min="-1" max="1" start="0"/>
    <Float64 name="v_f" valueReference="1" description="Machine frame velocity" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0"/>
    <Float64 name="F_seat" valueReference="2" description="Vertical force of the seat on the floor, positive up (SeatPlant's F_base: -g m_carried at rest)" causality="input" variability="continuous" unit="N" min="-1000000" max="1000000" start="0"/>
    <Float64 name="q_s" valueReference="3" description="Floor displacement at the seat mounting, from the rest position under the cab's weight and g m_seat" causality="output" variability="continuous" initial="calculated" unit="m" min="-1" max="1"/>
    <Float64 name="v_s" valueReference="4" description="Floor velocity at the seat mounting" causality="output" variability="continuous" initial="calculated" unit="m/s" min="-10" max="10"/>
    <Float64 name="a_s" valueReference="5" description="Floor acceleration at the seat mounting" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="delta_m" valueReference="6" description="Mount compression (positive: compressed), g (m_c + m_seat) / k_m at rest under the nominal load" causality="output" variability="continuous" initial="calculated" unit="m" min="-1" max="1"/>
    <Float64 name="F_mount" valueReference="7" description="Force of the mounts on the cab, positive up (what the frame carries, reversed)" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="m_c" valueReference="8" description="Cab mass on the mounts: shell, floor, the seat's fixed base, the operator's legs" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="100000" start="600"/>
    <Float64 name="k_m" valueReference="9" description="Vertical stiffness of all mounts together" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="2664800"/>
    <Float64 name="d_m" valueReference="10" description="Vertical damping of all mounts together" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="10000000" start="12723"/>
    <Float64 name="m_seat" valueReference="11" description="Mass the seat suspension carries, its static load on the floor (set SeatPlant's m_carried): the rest position q_s = q_f refers to it" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="10000" start="75"/>
    <Float64 name="g" valueReference="12" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100" start="9.81"/>
    <Float64 name="f_n" valueReference="13" description="Undamped natural frequency of the cab with m_seat rigidly on it" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="zeta" valueReference="14" description="Damping ratio of the mounts with m_seat rigidly on it" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="delta_0" valueReference="15" description="Static mount compression under the cab and m_seat" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies="0 1 2"/>
    <Output valueReference="6" dependencies="0"/>
    <Output valueReference="7" dependencies="0 1"/>
    <InitialUnknown valueReference="3" dependencies="0"/>
    <InitialUnknown valueReference="4" dependencies="1"/>
    <InitialUnknown valueReference="5" dependencies="2 8 11 12"/>
    <InitialUnknown valueReference="6" dependencies="8 9 11 12"/>
    <InitialUnknown valueReference="7" dependencies="8 11 12"/>
    <InitialUnknown valueReference="13" dependencies="8 9 11"/>
    <InitialUnknown valueReference="14" dependencies="8 9 10 11"/>
    <InitialUnknown valueReference="15" dependencies="8 9 11 12"/>
  </ModelStructure>
</fmiModelDescription>
