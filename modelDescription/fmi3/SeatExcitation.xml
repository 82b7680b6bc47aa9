<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SeatExcitation" instantiationToken="{00710d9d-ba9a-ed9b-ecdf-28de04bbda02}" description="ISO 7096 cabin-floor vibration, input spectral classes EM1-EM9" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="SeatExcitation" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, failed steps"/>
    <Category name="logCalls" description="Every FMI call, for tracing (verbose)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="8" description="Simulation time [s]" causality="independent" variability="continuous"/>
    <Float64 name="q_s" valueReference="0" description="Floor displacement" causality="output" variability="continuous" initial="calculated" unit="m" min="-1" max="1"/>
    <Float64 name="v_s" valueReference="1" description="Floor velocity" causality="output" variability="continuous" initial="calculated" unit="m/s" min="-10" max="10"/>
    <Float64 name="a_s" valueReference="2" description="Floor acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Int32 name="spectralClass" valueReference="3" description="ISO 7096 input spectral class: 1..9 for EM1..EM9" causality="parameter" variability="fixed" initial="exact" min="1" max="9" start="5"/>
    <Int32 name="seed" valueReference="4" description="Seed of the random source; the same seed gives the same signal everywhere" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="gain" valueReference="5" description="Amplitude factor on the class's signal (PSD scales with its square)" causality="parameter" variability="fixed" initial="exact" min="0" max="100" start="1"/>
    <Float64 name="fadeIn" valueReference="6" description="The signal fades in from rest over this time after the start time (a smooth quintic ramp; 0: none)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="100" start="1"/>
    <Float64 name="a_P" valueReference="7" description="The class's unweighted rms acceleration a_P* in its band, times gain" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="3 4 5 6"/>
    <InitialUnknown valueReference="1" dependencies="3 4 5 6"/>
    <InitialUnknown valueReference="2" dependencies="3 4 5 6"/>
    <InitialUnknown valueReference="7" dependencies="3 5"/>
  </ModelStructure>
</fmiModelDescription>
