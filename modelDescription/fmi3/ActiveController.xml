<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ActiveController" instantiationToken="{f671ad99-791c-2420-05a2-4bafd9425563}" description="Active seat controller: desired force (eq. 8), air-spring inverse model, valve PD predictors" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="ActiveController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="m2/V">
      <BaseUnit kg="-1" s="3" A="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <Float64 name="time" valueReference="32" description="Simulation time [s]" causality="independent" variability="continuous"/>
    <Float64 name="r" valueReference="0" description="Suspension deflection q_1 - q_s" causality="input" variability="continuous" unit="m" min="-1" max="1" start="0"/>
    <Float64 name="r_dot" valueReference="1" description="Suspension deflection rate" causality="input" variability="continuous" unit="m/s" min="-100" max="100" start="0"/>
    <Float64 name="v_1" valueReference="2" description="Seat velocity" causality="input" variability="continuous" unit="m/s" min="-100" max="100" start="0"/>
    <Float64 name="a_1" valueReference="3" description="Seat acceleration" causality="input" variability="continuous" unit="m/s2" min="-1000" max="1000" start="0"/>
    <Float64 name="p_as" valueReference="4" description="Air spring absolute pressure" causality="input" variability="continuous" unit="Pa" min="0" max="100000000" start="101325"/>
    <Float64 name="seatKind" valueReference="5" description="The plant's seatKind output: 0 (not connected) is not checked; anything but 3 (active) is warned about, once" causality="input" variability="discrete" min="0" max="3" start="0"/>
    <Float64 name="u_I" valueReference="6" description="Inlet valve control voltage (PD predictor, eq. 22), from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="V" min="0" max="1000"/>
    <Float64 name="u_E" valueReference="7" description="Exhaust valve control voltage (PD predictor, eq. 23), from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="V" min="0" max="1000"/>
    <Float64 name="F_az" valueReference="8" description="Desired control force on the seat, eq. 8, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="A_I" valueReference="9" description="Inlet valve effective area asked for, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="m2" min="0" max="1"/>
    <Float64 name="A_E" valueReference="10" description="Exhaust valve effective area asked for, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="m2" min="0" max="1"/>
    <Float64 name="K_a1" valueReference="11" description="Gain on the relative displacement (negative: restoring)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-1000000" max="1000000" start="-10000"/>
    <Float64 name="K_a2" valueReference="12" description="Gain on the absolute seat velocity (negative: skyhook damping)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="-100000" max="100000" start="-8000"/>
    <Float64 name="A_ef" valueReference="13" description="Air spring effective area" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0.00001" max="1" start="0.0065"/>
    <Float64 name="delta_s" valueReference="14" description="Spring leverage" causality="parameter" variability="fixed" initial="exact" min="0.01" max="10" start="0.5"/>
    <Float64 name="l_s0" valueReference="15" description="Air spring length at ride height" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.115"/>
    <Float64 name="V_res" valueReference="16" description="Additional fixed reservoir volume" causality="parameter" variability="fixed" initial="exact" unit="m3" min="0" max="1" start="0"/>
    <Float64 name="p_0" valueReference="17" description="Atmospheric pressure" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="10000000" start="101325"/>
    <Float64 name="p_s" valueReference="18" description="Supply pressure (absolute)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="100000000" start="800000"/>
    <Float64 name="R" valueReference="19" description="Gas constant of air" causality="parameter" variability="fixed" initial="exact" unit="J/(kg.K)" min="1" max="10000" start="287"/>
    <Float64 name="T_0" valueReference="20" description="Air temperature" causality="parameter" variability="fixed" initial="exact" unit="K" min="1" max="10000" start="293.15"/>
    <Float64 name="kappa" valueReference="21" description="Isentropic exponent" causality="parameter" variability="fixed" initial="exact" min="1.01" max="2" start="1.4"/>
    <Float64 name="A_max" valueReference="22" description="Largest valve effective area" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" max="1" start="0.00002"/>
    <Float64 name="u_max" valueReference="23" description="Largest valve control voltage" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="10"/>
    <Float64 name="k_I" valueReference="24" description="Inlet valve static gain" causality="parameter" variability="fixed" initial="exact" unit="m2/V" min="0.000000000001" max="1" start="0.0000020000000000000003"/>
    <Float64 name="k_E" valueReference="25" description="Exhaust valve static gain" causality="parameter" variability="fixed" initial="exact" unit="m2/V" min="0.000000000001" max="1" start="0.0000020000000000000003"/>
    <Float64 name="t_I" valueReference="26" description="Inlet valve time constant" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.01"/>
    <Float64 name="t_E" valueReference="27" description="Exhaust valve time constant" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.01"/>
    <Float64 name="p_as0" valueReference="28" description="Static air spring pressure; 0 takes the first sample of the p_as input between p_0 and p_s" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="100000000" start="0"/>
    <Float64 name="K_p" valueReference="29" description="Pressure feedback on p* - p_as against drift (0: the paper's pure inverse model)" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0" max="1000" start="2"/>
    <Float64 name="sampleTime" valueReference="30" description="Controller sample period (the outputs follow each sample one period later); 0 samples at every communication point" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="1000" start="0"/>
    <Float64 name="p_ref" valueReference="31" description="The static pressure in use: p_as0, or the first valid sample of p_as (0 until then)" causality="output" variability="discrete" initial="calculated" unit="Pa" min="0" max="100000000"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <InitialUnknown valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="8" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="31" dependencies="28"/>
  </ModelStructure>
</fmiModelDescription>
