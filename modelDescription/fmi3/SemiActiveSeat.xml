<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SemiActiveSeat" instantiationToken="{059ef87e-ccbf-341d-f581-eac2c34c0a62}" description="The calibrated semi-active seat (MR damper) with its controller and the seated operator, as one FMU" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="SemiActiveSeat" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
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
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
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
    <Float64 name="time" valueReference="72" description="Simulation time [s]" causality="independent" variability="continuous"/>
    <Float64 name="q_s" valueReference="0" description="Cabin floor (suspension base) displacement" causality="input" variability="continuous" unit="m" min="-1" max="1" start="0"/>
    <Float64 name="v_s" valueReference="1" description="Cabin floor velocity" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0"/>
    <Float64 name="a_1" valueReference="2" description="Seat acceleration (the seat accelerometer)" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="v_1" valueReference="3" description="Seat velocity" causality="output" variability="continuous" initial="calculated" unit="m/s" min="-100" max="100"/>
    <Float64 name="q_1" valueReference="4" description="Seat displacement" causality="output" variability="continuous" initial="calculated" unit="m" min="-100" max="100"/>
    <Float64 name="r" valueReference="5" description="Suspension deflection q_1 - q_s (0 at ride height)" causality="output" variability="continuous" initial="calculated" unit="m" min="-1" max="1"/>
    <Float64 name="r_dot" valueReference="6" description="Suspension deflection rate" causality="output" variability="continuous" initial="calculated" unit="m/s" min="-100" max="100"/>
    <Float64 name="p_as" valueReference="7" description="Air spring absolute pressure" causality="output" variability="continuous" initial="calculated" unit="Pa" min="0" max="100000000"/>
    <Float64 name="F_s" valueReference="8" description="Air spring element force over its static value, A_ef (p_as - p_as0)" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="i_mr" valueReference="9" description="MR damper current (0 but for the semi-active seat)" causality="output" variability="continuous" initial="calculated" unit="A" min="0" max="100"/>
    <Float64 name="a_2" valueReference="10" description="Pelvis and thighs acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_3" valueReference="11" description="Viscera acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_4" valueReference="12" description="Upper torso acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_5" valueReference="13" description="Head and neck acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="F_d" valueReference="14" description="Damper element force" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="F_sz" valueReference="15" description="Total suspension force on the seat (spring, damper, friction, end-stops)" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="E_mech" valueReference="16" description="Mechanical energy of seat and body (kinetic, links, closed air spring, buffers); with the floor at rest it can only decrease (the active seat's open spring is not counted)" causality="output" variability="continuous" initial="calculated" unit="J" min="-1000000000" max="1000000000"/>
    <Float64 name="substeps" valueReference="17" description="RK4 substeps the last communication step took (0 before the first step): what internalStep = 0 chose for it" causality="output" variability="discrete" initial="calculated" min="0" max="20000"/>
    <Float64 name="F_base" valueReference="18" description="Vertical force of the seat on the cabin floor at its mounting, positive up: the reaction to F_sz plus the weight the suspension carries, so -g m_carried at rest. It depends directly on q_s and v_s (through the deflection and its rate): connect it to a cab model's seat force input" causality="output" variability="continuous" initial="calculated" unit="N" min="-1000000" max="1000000"/>
    <Float64 name="seatKind" valueReference="19" description="The seat kind this plant runs (the suspension parameter): connect it to a controller's seatKind, which warns about a plant of another kind" causality="output" variability="discrete" initial="calculated" min="1" max="3"/>
    <Float64 name="bodyMass" valueReference="20" description="Operator body mass; every body coefficient is scaled by bodyMass / bodyMassRef" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="75"/>
    <Float64 name="bodyMassRef" valueReference="21" description="Body mass that m_2..m_5, c_ij, d_ij describe" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="250" start="75"/>
    <Float64 name="m_1" valueReference="22" description="Suspended seat mass (frame, cushion base)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.1" max="500" start="20"/>
    <Float64 name="m_2" valueReference="23" description="Pelvis and thighs mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="27"/>
    <Float64 name="m_3" valueReference="24" description="Viscera mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="6"/>
    <Float64 name="m_4" valueReference="25" description="Upper torso mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="17"/>
    <Float64 name="m_5" valueReference="26" description="Head and neck mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="5"/>
    <Float64 name="c_12" valueReference="27" description="Cushion / buttocks stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="100000"/>
    <Float64 name="c_23" valueReference="28" description="Pelvis-viscera stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="60000"/>
    <Float64 name="c_24" valueReference="29" description="Pelvis-torso stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="30000"/>
    <Float64 name="c_45" valueReference="30" description="Torso-head stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="90000"/>
    <Float64 name="d_12" valueReference="31" description="Cushion / buttocks damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="1500"/>
    <Float64 name="d_23" valueReference="32" description="Pelvis-viscera damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="700"/>
    <Float64 name="d_24" valueReference="33" description="Pelvis-torso damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="1200"/>
    <Float64 name="d_45" valueReference="34" description="Torso-head damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="400"/>
    <Float64 name="g" valueReference="35" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100" start="9.81"/>
    <Float64 name="A_ef" valueReference="36" description="Air spring effective area" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0.00001" max="1" start="0.0065"/>
    <Float64 name="delta_s" valueReference="37" description="Spring leverage: the spring moves delta_s r" causality="parameter" variability="fixed" initial="exact" min="0.01" max="10" start="0.5"/>
    <Float64 name="l_s0" valueReference="38" description="Air spring length at ride height" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.06639201799147744"/>
    <Float64 name="V_res" valueReference="39" description="Additional fixed reservoir volume" causality="parameter" variability="fixed" initial="exact" unit="m3" min="0" max="1" start="0"/>
    <Float64 name="p_0" valueReference="40" description="Atmospheric pressure" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="10000000" start="101325"/>
    <Float64 name="n_poly" valueReference="41" description="Polytropic exponent of the air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact" min="1" max="1.67" start="1"/>
    <Float64 name="delta_d" valueReference="42" description="Damper leverage: the damper moves delta_d r" causality="parameter" variability="fixed" initial="exact" min="0.01" max="10" start="0.5"/>
    <Float64 name="F_c" valueReference="43" description="Linkage Coulomb friction force" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="21.064521946682202"/>
    <Float64 name="v_eps" valueReference="44" description="Velocity that regularizes sgn as tanh(v / v_eps)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.000001" max="1" start="0.005"/>
    <Float64 name="F_st" valueReference="45" description="Stribeck excess of the linkage friction: F_fr = -(F_c + F_st exp(-(r_dot / v_st)^2)) tanh(r_dot / v_eps), breakaway F_c + F_st (0: Coulomb)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="0"/>
    <Float64 name="v_st" valueReference="46" description="Stribeck velocity: the friction falls from F_c + F_st at rest to F_c above it" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.00001" max="10" start="0.02"/>
    <Float64 name="r_free" valueReference="47" description="Free travel either side of ride height before the buffers" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="1" start="0.04"/>
    <Float64 name="k_es" valueReference="48" description="End-stop buffer stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="50000"/>
    <Float64 name="d_es" valueReference="49" description="End-stop buffer damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="500"/>
    <Float64 name="a1_mr" valueReference="50" description="MR damping per ampere: d_mr = a1_mr i + a0_mr" causality="parameter" variability="fixed" initial="exact" unit="N.s/(m.A)" min="0" max="1000000" start="1600"/>
    <Float64 name="a0_mr" valueReference="51" description="MR damping at zero current" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="477.70974313763423"/>
    <Float64 name="b2_mr" valueReference="52" description="MR friction, quadratic: f_mr = b2_mr i^2 + b1_mr i + b0_mr" causality="parameter" variability="fixed" initial="exact" unit="N/A2" min="-100000" max="100000" start="-150"/>
    <Float64 name="b1_mr" valueReference="53" description="MR friction, linear" causality="parameter" variability="fixed" initial="exact" unit="N/A" min="-100000" max="100000" start="700"/>
    <Float64 name="b0_mr" valueReference="54" description="MR friction at zero current" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="10"/>
    <Float64 name="i_max" valueReference="55" description="Largest MR current" causality="parameter" variability="fixed" initial="exact" unit="A" min="0" max="100" start="1.5"/>
    <Float64 name="k_mr" valueReference="56" description="MR current driver gain: t_mr i' + i = k_mr u_mr" causality="parameter" variability="fixed" initial="exact" unit="A/V" min="0.000000001" max="100" start="0.5"/>
    <Float64 name="t_mr" valueReference="57" description="MR current driver time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.015"/>
    <Float64 name="u_mr_max" valueReference="58" description="Largest MR control voltage (u_mr is clamped to [0, u_mr_max])" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="5"/>
    <Float64 name="r_0" valueReference="59" description="Initial deflection from ride height (free-decay tests)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-0.2" max="0.2" start="0"/>
    <Float64 name="internalStep" valueReference="60" description="Internal RK4 step: 0 (default) chooses the substeps automatically from the stability limit of these parameters and an error estimate; a positive value fixes the longest substep (each communication step is split evenly)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="0.01" start="0"/>
    <Float64 name="p_as0" valueReference="61" description="Static air spring pressure carrying seat and operator at ride height" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Pa"/>
    <Float64 name="m_carried" valueReference="62" description="Mass the seat suspension carries, m_1 + m_supported: the floor carries its weight through F_base (a cab model's static load from the seat)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="m_supported" valueReference="63" description="Body mass supported by the seat (m_2 + m_3 + m_4 + m_5, scaled)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="stableStep" valueReference="64" description="Longest RK4 step that is stable on every mode of the plant linearized at its stiffest (friction slope (F_c + F_st) / v_eps and MR damper at zero velocity, end-stops engaged); internalStep = 0 uses 0.9 of it at most" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="f_n" valueReference="65" description="Linearized natural frequency of the seat with the body as a rigid load" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="u_mr" valueReference="66" description="MR damper control voltage (PD predictor, eq. 14), from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="V" min="0" max="1000"/>
    <Float64 name="F_az" valueReference="67" description="Desired control force on the seat, eq. 8, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="i_mr_ref" valueReference="68" description="MR current the inverse model asks for, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="A" min="0" max="100"/>
    <Float64 name="K_a1" valueReference="69" description="Gain on the relative displacement (negative: restoring)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-1000000" max="1000000" start="-4994.413461482261"/>
    <Float64 name="K_a2" valueReference="70" description="Gain on the absolute seat velocity (negative: skyhook damping)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="-100000" max="100000" start="-1784.920278190731"/>
    <Float64 name="sampleTime" valueReference="71" description="Controller sample period (the outputs follow each sample one period later); 0 samples at every communication point" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="1000" start="0.001"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies="0 1"/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies="20 21 22 23 24 25 26 35 36 37 38 39 40 41 47 48 59"/>
    <InitialUnknown valueReference="3" dependencies="1"/>
    <InitialUnknown valueReference="4" dependencies="0 59"/>
    <InitialUnknown valueReference="5" dependencies="59"/>
    <InitialUnknown valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies="20 21 22 23 24 25 26 35 36 37 38 39 40 41 59"/>
    <InitialUnknown valueReference="8" dependencies="20 21 22 23 24 25 26 35 36 37 38 39 40 41 59"/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="11" dependencies=""/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies="20 21 22 23 24 25 26 35 36 37 38 39 40 41 47 48 59"/>
    <InitialUnknown valueReference="16" dependencies="1 20 21 22 23 24 25 26 35 36 37 38 39 40 41 47 48 59"/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="18" dependencies="20 21 22 23 24 25 26 35 36 37 38 39 40 41 47 48 59"/>
    <InitialUnknown valueReference="19" dependencies=""/>
    <InitialUnknown valueReference="61" dependencies="20 21 22 23 24 25 26 35 36 37 40"/>
    <InitialUnknown valueReference="62" dependencies="20 21 22 23 24 25 26"/>
    <InitialUnknown valueReference="63" dependencies="20 21 23 24 25 26"/>
    <InitialUnknown valueReference="64" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 48 49 50 51 52 53 54 55 57"/>
    <InitialUnknown valueReference="65" dependencies="20 21 22 23 24 25 26 35 36 37 38 39 40 41"/>
    <InitialUnknown valueReference="66" dependencies=""/>
    <InitialUnknown valueReference="67" dependencies=""/>
    <InitialUnknown valueReference="68" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
