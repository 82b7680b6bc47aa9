<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ActiveSeat" instantiationToken="{f4a603b2-1e98-a0dc-464e-3e3a817d1593}" description="The calibrated active seat (valves on the air spring) with its controller and the seated operator, as one FMU" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="ActiveSeat" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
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
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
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
    <Float64 name="time" valueReference="84" description="Simulation time [s]" causality="independent" variability="continuous"/>
    <Float64 name="q_s" valueReference="0" description="Cabin floor (suspension base) displacement" causality="input" variability="continuous" unit="m" min="-1" max="1" start="0"/>
    <Float64 name="v_s" valueReference="1" description="Cabin floor velocity" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0"/>
    <Float64 name="a_1" valueReference="2" description="Seat acceleration (the seat accelerometer)" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="v_1" valueReference="3" description="Seat velocity" causality="output" variability="continuous" initial="calculated" unit="m/s" min="-100" max="100"/>
    <Float64 name="q_1" valueReference="4" description="Seat displacement" causality="output" variability="continuous" initial="calculated" unit="m" min="-100" max="100"/>
    <Float64 name="r" valueReference="5" description="Suspension deflection q_1 - q_s (0 at ride height)" causality="output" variability="continuous" initial="calculated" unit="m" min="-1" max="1"/>
    <Float64 name="r_dot" valueReference="6" description="Suspension deflection rate" causality="output" variability="continuous" initial="calculated" unit="m/s" min="-100" max="100"/>
    <Float64 name="p_as" valueReference="7" description="Air spring absolute pressure" causality="output" variability="continuous" initial="calculated" unit="Pa" min="0" max="100000000"/>
    <Float64 name="F_s" valueReference="8" description="Air spring element force over its static value, A_ef (p_as - p_as0)" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="a_2" valueReference="9" description="Pelvis and thighs acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_3" valueReference="10" description="Viscera acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_4" valueReference="11" description="Upper torso acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_5" valueReference="12" description="Head and neck acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="F_d" valueReference="13" description="Damper element force" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="F_sz" valueReference="14" description="Total suspension force on the seat (spring, damper, friction, end-stops)" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="E_mech" valueReference="15" description="Mechanical energy of seat and body (kinetic, links, closed air spring, buffers); with the floor at rest it can only decrease (the active seat's open spring is not counted)" causality="output" variability="continuous" initial="calculated" unit="J" min="-1000000000" max="1000000000"/>
    <Float64 name="A_Iv" valueReference="16" description="Inlet valve effective area in effect (active seat)" causality="output" variability="continuous" initial="calculated" unit="m2" min="0" max="1"/>
    <Float64 name="A_Ev" valueReference="17" description="Exhaust valve effective area in effect (active seat)" causality="output" variability="continuous" initial="calculated" unit="m2" min="0" max="1"/>
    <Float64 name="mdot_I" valueReference="18" description="Air mass flow into the spring (active seat)" causality="output" variability="continuous" initial="calculated" unit="kg/s" min="0" max="1000"/>
    <Float64 name="mdot_E" valueReference="19" description="Air mass flow out of the spring (active seat)" causality="output" variability="continuous" initial="calculated" unit="kg/s" min="0" max="1000"/>
    <Float64 name="substeps" valueReference="20" description="RK4 substeps the last communication step took (0 before the first step): what internalStep = 0 chose for it" causality="output" variability="discrete" initial="calculated" min="0" max="20000"/>
    <Float64 name="F_base" valueReference="21" description="Vertical force of the seat on the cabin floor at its mounting, positive up: the reaction to F_sz plus the weight the suspension carries, so -g m_carried at rest. It depends directly on q_s and v_s (through the deflection and its rate): connect it to a cab model's seat force input" causality="output" variability="continuous" initial="calculated" unit="N" min="-1000000" max="1000000"/>
    <Float64 name="seatKind" valueReference="22" description="The seat kind this plant runs (the suspension parameter): connect it to a controller's seatKind, which warns about a plant of another kind" causality="output" variability="discrete" initial="calculated" min="1" max="3"/>
    <Float64 name="bodyMass" valueReference="23" description="Operator body mass; every body coefficient is scaled by bodyMass / bodyMassRef" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="75"/>
    <Float64 name="bodyMassRef" valueReference="24" description="Body mass that m_2..m_5, c_ij, d_ij describe" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="250" start="75"/>
    <Float64 name="m_1" valueReference="25" description="Suspended seat mass (frame, cushion base)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.1" max="500" start="20"/>
    <Float64 name="m_2" valueReference="26" description="Pelvis and thighs mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="27"/>
    <Float64 name="m_3" valueReference="27" description="Viscera mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="6"/>
    <Float64 name="m_4" valueReference="28" description="Upper torso mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="17"/>
    <Float64 name="m_5" valueReference="29" description="Head and neck mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="5"/>
    <Float64 name="c_12" valueReference="30" description="Cushion / buttocks stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="100000"/>
    <Float64 name="c_23" valueReference="31" description="Pelvis-viscera stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="60000"/>
    <Float64 name="c_24" valueReference="32" description="Pelvis-torso stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="30000"/>
    <Float64 name="c_45" valueReference="33" description="Torso-head stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="90000"/>
    <Float64 name="d_12" valueReference="34" description="Cushion / buttocks damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="1500"/>
    <Float64 name="d_23" valueReference="35" description="Pelvis-viscera damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="700"/>
    <Float64 name="d_24" valueReference="36" description="Pelvis-torso damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="1200"/>
    <Float64 name="d_45" valueReference="37" description="Torso-head damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="400"/>
    <Float64 name="g" valueReference="38" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100" start="9.81"/>
    <Float64 name="A_ef" valueReference="39" description="Air spring effective area" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0.00001" max="1" start="0.0065"/>
    <Float64 name="delta_s" valueReference="40" description="Spring leverage: the spring moves delta_s r" causality="parameter" variability="fixed" initial="exact" min="0.01" max="10" start="0.5"/>
    <Float64 name="l_s0" valueReference="41" description="Air spring length at ride height" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.115"/>
    <Float64 name="V_res" valueReference="42" description="Additional fixed reservoir volume" causality="parameter" variability="fixed" initial="exact" unit="m3" min="0" max="1" start="0"/>
    <Float64 name="p_0" valueReference="43" description="Atmospheric pressure" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="10000000" start="101325"/>
    <Float64 name="n_poly" valueReference="44" description="Polytropic exponent of the air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact" min="1" max="1.67" start="1"/>
    <Float64 name="c_d" valueReference="45" description="Hydraulic damper coefficient at the element, compression" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="2373.5706046264304"/>
    <Float64 name="c_d_rebound" valueReference="46" description="Hydraulic damper coefficient at the element, rebound" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="2373.5706046264304"/>
    <Float64 name="n_cd" valueReference="47" description="Load exponent of the damper: c_d and c_d_rebound act as c (m_carried / m_cd_ref)^n_cd (0: a fixed damper; 0.5: the same damping ratio for every operator, as a damper valve set by the air-spring pressure)" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="0.000002464677693381212"/>
    <Float64 name="m_cd_ref" valueReference="48" description="Carried mass at which the damper has c_d and c_d_rebound" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="10000" start="75"/>
    <Float64 name="delta_d" valueReference="49" description="Damper leverage: the damper moves delta_d r" causality="parameter" variability="fixed" initial="exact" min="0.01" max="10" start="0.5"/>
    <Float64 name="F_c" valueReference="50" description="Linkage Coulomb friction force" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="10.975506065381667"/>
    <Float64 name="v_eps" valueReference="51" description="Velocity that regularizes sgn as tanh(v / v_eps)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.000001" max="1" start="0.005"/>
    <Float64 name="F_st" valueReference="52" description="Stribeck excess of the linkage friction: F_fr = -(F_c + F_st exp(-(r_dot / v_st)^2)) tanh(r_dot / v_eps), breakaway F_c + F_st (0: Coulomb)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="25.317170950232036"/>
    <Float64 name="v_st" valueReference="53" description="Stribeck velocity: the friction falls from F_c + F_st at rest to F_c above it" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.00001" max="10" start="0.06012941864278161"/>
    <Float64 name="r_free" valueReference="54" description="Free travel either side of ride height before the buffers" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="1" start="0.04"/>
    <Float64 name="k_es" valueReference="55" description="End-stop buffer stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="50000"/>
    <Float64 name="d_es" valueReference="56" description="End-stop buffer damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="500"/>
    <Float64 name="R" valueReference="57" description="Gas constant of air" causality="parameter" variability="fixed" initial="exact" unit="J/(kg.K)" min="1" max="10000" start="287"/>
    <Float64 name="T_0" valueReference="58" description="Air temperature" causality="parameter" variability="fixed" initial="exact" unit="K" min="1" max="10000" start="293.15"/>
    <Float64 name="kappa" valueReference="59" description="Isentropic exponent of the orifice flow" causality="parameter" variability="fixed" initial="exact" min="1.01" max="2" start="1.4"/>
    <Float64 name="p_s" valueReference="60" description="Supply pressure (absolute)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="100000000" start="800000"/>
    <Float64 name="A_max" valueReference="61" description="Largest valve effective area" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" max="1" start="0.0000398109466048596"/>
    <Float64 name="u_max" valueReference="62" description="Largest valve control voltage (u_I, u_E are clamped to [0, u_max])" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="10"/>
    <Float64 name="k_I" valueReference="63" description="Inlet valve gain: t_I A_I' + A_I = k_I u_I" causality="parameter" variability="fixed" initial="exact" unit="m2/V" min="0.000000000001" max="1" start="0.00000398109466048596"/>
    <Float64 name="k_E" valueReference="64" description="Exhaust valve gain: t_E A_E' + A_E = k_E u_E" causality="parameter" variability="fixed" initial="exact" unit="m2/V" min="0.000000000001" max="1" start="0.00000398109466048596"/>
    <Float64 name="t_I" valueReference="65" description="Inlet valve time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.023564718813991966"/>
    <Float64 name="t_E" valueReference="66" description="Exhaust valve time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.023564718813991966"/>
    <Float64 name="r_0" valueReference="67" description="Initial deflection from ride height (free-decay tests)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-0.2" max="0.2" start="0"/>
    <Float64 name="internalStep" valueReference="68" description="Internal RK4 step: 0 (default) chooses the substeps automatically from the stability limit of these parameters and an error estimate; a positive value fixes the longest substep (each communication step is split evenly)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="0.01" start="0"/>
    <Float64 name="p_as0" valueReference="69" description="Static air spring pressure carrying seat and operator at ride height" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Pa"/>
    <Float64 name="m_carried" valueReference="70" description="Mass the seat suspension carries, m_1 + m_supported: the floor carries its weight through F_base (a cab model's static load from the seat)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="m_supported" valueReference="71" description="Body mass supported by the seat (m_2 + m_3 + m_4 + m_5, scaled)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="stableStep" valueReference="72" description="Longest RK4 step that is stable on every mode of the plant linearized at its stiffest (friction slope (F_c + F_st) / v_eps and MR damper at zero velocity, end-stops engaged); internalStep = 0 uses 0.9 of it at most" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="f_n" valueReference="73" description="Linearized natural frequency of the seat with the body as a rigid load" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="u_I" valueReference="74" description="Inlet valve control voltage (PD predictor, eq. 22), from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="V" min="0" max="1000"/>
    <Float64 name="u_E" valueReference="75" description="Exhaust valve control voltage (PD predictor, eq. 23), from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="V" min="0" max="1000"/>
    <Float64 name="F_az" valueReference="76" description="Desired control force on the seat, eq. 8, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="A_I" valueReference="77" description="Inlet valve effective area asked for, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="m2" min="0" max="1"/>
    <Float64 name="A_E" valueReference="78" description="Exhaust valve effective area asked for, from the sample one period earlier" causality="output" variability="discrete" initial="calculated" unit="m2" min="0" max="1"/>
    <Float64 name="K_a1" valueReference="79" description="Gain on the relative displacement (negative: restoring)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-1000000" max="1000000" start="-16892.698652570194"/>
    <Float64 name="K_a2" valueReference="80" description="Gain on the absolute seat velocity (negative: skyhook damping)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="-100000" max="100000" start="-2403.083196740426"/>
    <Float64 name="K_p" valueReference="81" description="Pressure feedback on p* - p_as against drift (0: the paper's pure inverse model)" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0" max="1000" start="2"/>
    <Float64 name="sampleTime" valueReference="82" description="Controller sample period (the outputs follow each sample one period later); 0 samples at every communication point" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="1000" start="0.001"/>
    <Float64 name="p_ref" valueReference="83" description="The static pressure in use: p_as0, or the first valid sample of p_as (0 until then)" causality="output" variability="discrete" initial="calculated" unit="Pa" min="0" max="100000000"/>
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
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies="0 1"/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="78" dependencies=""/>
    <Output valueReference="83" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies="23 24 25 26 27 28 29 38 39 40 41 42 43 44 54 55 67"/>
    <InitialUnknown valueReference="3" dependencies="1"/>
    <InitialUnknown valueReference="4" dependencies="0 67"/>
    <InitialUnknown valueReference="5" dependencies="67"/>
    <InitialUnknown valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies="23 24 25 26 27 28 29 38 39 40 41 42 43 44 67"/>
    <InitialUnknown valueReference="8" dependencies="23 24 25 26 27 28 29 38 39 40 41 42 43 44 67"/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="11" dependencies=""/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies="23 24 25 26 27 28 29 38 39 40 41 42 43 44 54 55 67"/>
    <InitialUnknown valueReference="15" dependencies="1 23 24 25 26 27 28 29 54 55 67"/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="18" dependencies=""/>
    <InitialUnknown valueReference="19" dependencies=""/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies="23 24 25 26 27 28 29 38 39 40 41 42 43 44 54 55 67"/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="69" dependencies="23 24 25 26 27 28 29 38 39 40 43"/>
    <InitialUnknown valueReference="70" dependencies="23 24 25 26 27 28 29"/>
    <InitialUnknown valueReference="71" dependencies="23 24 26 27 28 29"/>
    <InitialUnknown valueReference="72" dependencies="23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 54 55 56 57 58 59 61 65 66"/>
    <InitialUnknown valueReference="73" dependencies="23 24 25 26 27 28 29 38 39 40 41 42 43 44"/>
    <InitialUnknown valueReference="74" dependencies=""/>
    <InitialUnknown valueReference="75" dependencies=""/>
    <InitialUnknown valueReference="76" dependencies=""/>
    <InitialUnknown valueReference="77" dependencies=""/>
    <InitialUnknown valueReference="78" dependencies=""/>
    <InitialUnknown valueReference="83" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
