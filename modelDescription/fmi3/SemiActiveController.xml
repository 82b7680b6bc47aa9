<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SemiActiveController" instantiationToken="{23a8063d-b8f6-0b3d-0e35-d3e7dcafba8a}" description="Semi-active seat controller: desired force (eq. 8), MR damper inverse model, PD predictor" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="SemiActiveController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s/(m.A)">
      <BaseUnit kg="1" s="-1" A="-1"/>
    </Unit>
    <Unit name="N/A2">
      <BaseUnit kg="1" m="1" s="-2" A="-2"/>
    </Unit>
    <Unit name="N/A">
      <BaseUnit kg="1" m="1" s="-2" A="-1"/>
    </Unit>
    <Unit name="A/V">
      <BaseUnit kg="-1" m="-2" s="3" A="2"/>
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
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="22" description="Simulation time [s]" causality="independent" variability="continuous"/>
    <Float64 name="r" valueReference="0" description="Suspension deflection q_1 - q_s" causality="input" variability="continuous" unit="m" min="-1" max="1" start="0"/>
    <Float64 name="r_dot" valueReference="1" description="Suspension deflection rate" causality="input" variability="continuous" unit="m/s" min="-100" max="100" start="0"/>
    <Float64 name="v_1" valueReference="2" description="Seat velocity" causality="input" variability="continuous" unit="m/s" min="-100" max="100" start="0"/>
    <Float64 name="a_1" valueReference="3" description="Seat acceleration (not used by the semi-active law)" causality="input" variability="continuous" unit="m/s2" min="-1000" max="1000" start="0"/>
    <Float64 name="seatKind" valueReference="4" description="The plant's seatKind output: 0 (not connected) is not checked; anything but 2 (semi-active) is warned about, once" causality="input" variability="discrete" min="0" max="3" start="0"/>
    <Float64 name="u_mr" valueReference="5" description="MR damper control voltage (PD predictor, eq. 14), from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="V" min="0" max="1000"/>
    <Float64 name="F_az" valueReference="6" description="Desired control force on the seat, eq. 8, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="i_mr_ref" valueReference="7" description="MR current the inverse model asks for, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="A" min="0" max="100"/>
    <Float64 name="K_a1" valueReference="8" description="Gain on the relative displacement (negative: restoring)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="K_a2" valueReference="9" description="Gain on the absolute seat velocity (negative: skyhook damping)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="-100000" max="100000" start="-600"/>
    <Float64 name="a1_mr" valueReference="10" description="MR damping per ampere (model of the damper)" causality="parameter" variability="fixed" initial="exact" unit="N.s/(m.A)" min="0" max="1000000" start="1600"/>
    <Float64 name="a0_mr" valueReference="11" description="MR damping at zero current" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="200"/>
    <Float64 name="b2_mr" valueReference="12" description="MR friction, quadratic" causality="parameter" variability="fixed" initial="exact" unit="N/A2" min="-100000" max="100000" start="-150"/>
    <Float64 name="b1_mr" valueReference="13" description="MR friction, linear" causality="parameter" variability="fixed" initial="exact" unit="N/A" min="-100000" max="100000" start="700"/>
    <Float64 name="b0_mr" valueReference="14" description="MR friction at zero current" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="10"/>
    <Float64 name="i_max" valueReference="15" description="Largest MR current" causality="parameter" variability="fixed" initial="exact" unit="A" min="0" max="100" start="1.5"/>
    <Float64 name="k_mr" valueReference="16" description="Static gain of the current driver" causality="parameter" variability="fixed" initial="exact" unit="A/V" min="0.000000001" max="100" start="0.5"/>
    <Float64 name="t_mr" valueReference="17" description="Time constant of the current driver" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.015"/>
    <Float64 name="u_mr_max" valueReference="18" description="Largest control voltage" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="5"/>
    <Float64 name="delta_d" valueReference="19" description="Damper leverage" causality="parameter" variability="fixed" initial="exact" min="0.01" max="10" start="0.5"/>
    <Float64 name="v_eps" valueReference="20" description="Velocity of the tanh that stands in for sgn, as in the plant" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.000001" max="1" start="0.005"/>
    <Float64 name="sampleTime" valueReference="21" description="Controller sample period (the outputs follow each sample one period later); 0 samples at every communication point" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="1000" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
