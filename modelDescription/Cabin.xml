<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Cabin" guid="{f5fa7076-a1ef-caa0-9cf9-529e2e22c6ef}" description="Cab on elastomer mounts over the machine frame, carrying the seat" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Cabin" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="q_f" valueReference="0" description="Machine frame displacement under the mounts" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_f" valueReference="1" description="Machine frame velocity" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_seat" valueReference="2" description="Vertical force of the seat on the floor, positive up (SeatPlant's F_base: -g m_carried at rest)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_s" valueReference="3" description="Floor displacement at the seat mounting, from the rest position under the cab's weight and g m_seat" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="v_s" valueReference="4" description="Floor velocity at the seat mounting" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="a_s" valueReference="5" description="Floor acceleration at the seat mounting" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="delta_m" valueReference="6" description="Mount compression (positive: compressed), g (m_c + m_seat) / k_m at rest under the nominal load" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="F_mount" valueReference="7" description="Force of the mounts on the cab, positive up (what the frame carries, reversed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-10000000" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="m_c" valueReference="8" description="Cab mass on the mounts: shell, floor, the seat's fixed base, the operator's legs" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="100000" start="600"/>
    </ScalarVariable>
    <ScalarVariable name="k_m" valueReference="9" description="Vertical stiffness of all mounts together" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="2664800"/>
    </ScalarVariable>
    <ScalarVariable name="d_m" valueReference="10" description="Vertical damping of all mounts together" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="12723"/>
    </ScalarVariable>
    <ScalarVariable name="m_seat" valueReference="11" description="Mass the seat suspension carries, its static load on the floor (set SeatPlant's m_carried): the rest position q_s = q_f refers to it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="10000" start="75"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="12" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="f_n" valueReference="13" description="Undamped natural frequency of the cab with m_seat rigidly on it" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="14" description="Damping ratio of the mounts with m_seat rigidly on it" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="delta_0" valueReference="15" description="Static mount compression under the cab and m_seat" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies="1 2 3"/>
      <Unknown index="7" dependencies="1"/>
      <Unknown index="8" dependencies="1 2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="1"/>
      <Unknown index="5" dependencies="2"/>
      <Unknown index="6" dependencies="3 9 12 13"/>
      <Unknown index="7" dependencies="9 10 12 13"/>
      <Unknown index="8" dependencies="9 12 13"/>
      <Unknown index="14" dependencies="9 10 12"/>
      <Unknown index="15" dependencies="9 10 11 12"/>
      <Unknown index="16" dependencies="9 10 12 13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
