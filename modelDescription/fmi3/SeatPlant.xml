<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SeatPlant" instantiationToken="{61e2e20d-c7e2-13fa-b7de-02c21088f6cd}" description="Seated operator (ISO 5982-type 4-mass body) on a scissor-linkage seat with air spring, damper, friction and end-stops" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="SeatPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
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
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="m2/V">
      <BaseUnit kg="-1" s="3" A="1"/>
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
    <Float64 name="time" valueReference="88" description="Simulation time [s]" causality="independent" variability="continuous"/>
    <Float64 name="q_s" valueReference="0" description="Cabin floor (suspension base) displacement" causality="input" variability="continuous" unit="m" min="-1" max="1" start="0"/>
    <Float64 name="v_s" valueReference="1" description="Cabin floor velocity" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0"/>
    <Float64 name="u_mr" valueReference="2" description="MR damper control voltage, held over each step (semi-active seat; the passive seat ignores it)" causality="input" variability="discrete" unit="V" min="-1000" max="1000" start="0"/>
    <Float64 name="u_I" valueReference="3" description="Inlet valve control voltage, held over each step (active seat; the passive seat ignores it)" causality="input" variability="discrete" unit="V" min="-1000" max="1000" start="0"/>
    <Float64 name="u_E" valueReference="4" description="Exhaust valve control voltage, held over each step (active seat; the passive seat ignores it)" causality="input" variability="discrete" unit="V" min="-1000" max="1000" start="0"/>
    <Float64 name="a_1" valueReference="5" description="Seat acceleration (the seat accelerometer)" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="v_1" valueReference="6" description="Seat velocity" causality="output" variability="continuous" initial="calculated" unit="m/s" min="-100" max="100"/>
    <Float64 name="q_1" valueReference="7" description="Seat displacement" causality="output" variability="continuous" initial="calculated" unit="m" min="-100" max="100"/>
    <Float64 name="r" valueReference="8" description="Suspension deflection q_1 - q_s (0 at ride height)" causality="output" variability="continuous" initial="calculated" unit="m" min="-1" max="1"/>
    <Float64 name="r_dot" valueReference="9" description="Suspension deflection rate" causality="output" variability="continuous" initial="calculated" unit="m/s" min="-100" max="100"/>
    <Float64 name="p_as" valueReference="10" description="Air spring absolute pressure" causality="output" variability="continuous" initial="calculated" unit="Pa" min="0" max="100000000"/>
    <Float64 name="F_s" valueReference="11" description="Air spring element force over its static value, A_ef (p_as - p_as0)" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="i_mr" valueReference="12" description="MR damper current (0 but for the semi-active seat)" causality="output" variability="continuous" initial="calculated" unit="A" min="0" max="100"/>
    <Float64 name="a_2" valueReference="13" description="Pelvis and thighs acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_3" valueReference="14" description="Viscera acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_4" valueReference="15" description="Upper torso acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="a_5" valueReference="16" description="Head and neck acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2" min="-1000" max="1000"/>
    <Float64 name="F_d" valueReference="17" description="Damper element force" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="F_sz" valueReference="18" description="Total suspension force on the seat (spring, damper, friction, end-stops)" causality="output" variability="continuous" initial="calculated" unit="N" min="-10000000" max="10000000"/>
    <Float64 name="E_mech" valueReference="19" description="Mechanical energy of seat and body (kinetic, links, closed air spring, buffers); with the floor at rest it can only decrease (the active seat's open spring is not counted)" causality="output" variability="continuous" initial="calculated" unit="J" min="-1000000000" max="1000000000"/>
    <Float64 name="A_Iv" valueReference="20" description="Inlet valve effective area in effect (active seat)" causality="output" variability="continuous" initial="calculated" unit="m2" min="0" max="1"/>
    <Float64 name="A_Ev" valueReference="21" description="Exhaust valve effective area in effect (active seat)" causality="output" variability="continuous" initial="calculated" unit="m2" min="0" max="1"/>
    <Float64 name="mdot_I" valueReference="22" description="Air mass flow into the spring (active seat)" causality="output" variability="continuous" initial="calculated" unit="kg/s" min="0" max="1000"/>
    <Float64 name="mdot_E" valueReference="23" description="Air mass flow out of the spring (active seat)" causality="output" variability="continuous" initial="calculated" unit="kg/s" min="0" max="1000"/>
    <Float64 name="substeps" valueReference="24" description="RK4 substeps the last communication step took (0 before the first step): what internalStep = 0 chose for it" causality="output" variability="discrete" initial="calculated" min="0" max="20000"/>
    <Float64 name="F_base" valueReference="25" description="Vertical force of the seat on the cabin floor at its mounting, positive up: the reaction to F_sz plus the weight the suspension carries, so -g m_carried at rest. It depends directly on q_s and v_s (through the deflection and its rate): connect it to a cab model's seat force input" causality="output" variability="continuous" initial="calculated" unit="N" min="-1000000" max="1000000"/>
    <Float64 name="seatKind" valueReference="26" description="The seat kind this plant runs (the suspension parameter): connect it to a controller's seatKind, which warns about a plant of another kind" causality="output" variability="discrete" initial="calculated" min="1" max="3"/>
    <Int32 name="suspension" valueReference="27" description="Seat kind: 1 passive, 2 semi-active (MR damper), 3 active (valves on the air spring)" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="1"/>
    <Float64 name="bodyMass" valueReference="28" description="Operator body mass; every body coefficient is scaled by bodyMass / bodyMassRef" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="75"/>
    <Float64 name="bodyMassRef" valueReference="29" description="Body mass that m_2..m_5, c_ij, d_ij describe" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="250" start="75"/>
    <Float64 name="m_1" valueReference="30" description="Suspended seat mass (frame, cushion base)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.1" max="500" start="20"/>
    <Float64 name="m_2" valueReference="31" description="Pelvis and thighs mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="27"/>
    <Float64 name="m_3" valueReference="32" description="Viscera mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="6"/>
    <Float64 name="m_4" valueReference="33" description="Upper torso mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="17"/>
    <Float64 name="m_5" valueReference="34" description="Head and neck mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="250" start="5"/>
    <Float64 name="c_12" valueReference="35" description="Cushion / buttocks stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="100000"/>
    <Float64 name="c_23" valueReference="36" description="Pelvis-viscera stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="60000"/>
    <Float64 name="c_24" valueReference="37" description="Pelvis-torso stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="30000"/>
    <Float64 name="c_45" valueReference="38" description="Torso-head stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="90000"/>
    <Float64 name="d_12" valueReference="39" description="Cushion / buttocks damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="1500"/>
    <Float64 name="d_23" valueReference="40" description="Pelvis-viscera damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="700"/>
    <Float64 name="d_24" valueReference="41" description="Pelvis-torso damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="1200"/>
    <Float64 name="d_45" valueReference="42" description="Torso-head damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="400"/>
    <Float64 name="g" valueReference="43" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100" start="9.81"/>
    <Float64 name="A_ef" valueReference="44" description="Air spring effective area" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0.00001" max="1" start="0.0065"/>
    <Float64 name="delta_s" valueReference="45" description="Spring leverage: the spring moves delta_s r" causality="parameter" variability="fixed" initial="exact" min="0.01" max="10" start="0.5"/>
    <Float64 name="l_s0" valueReference="46" description="Air spring length at ride height" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="0.09728"/>
    <Float64 name="V_res" valueReference="47" description="Additional fixed reservoir volume" causality="parameter" variability="fixed" initial="exact" unit="m3" min="0" max="1" start="0"/>
    <Float64 name="p_0" valueReference="48" description="Atmospheric pressure" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="10000000" start="101325"/>
    <Float64 name="n_poly" valueReference="49" description="Polytropic exponent of the air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact" min="1" max="1.67" start="1"/>
    <Float64 name="c_d" valueReference="50" description="Hydraulic damper coefficient at the element, compression" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="2676"/>
    <Float64 name="c_d_rebound" valueReference="51" description="Hydraulic damper coefficient at the element, rebound" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="2958"/>
    <Float64 name="n_cd" valueReference="52" description="Load exponent of the damper: c_d and c_d_rebound act as c (m_carried / m_cd_ref)^n_cd (0: a fixed damper; 0.5: the same damping ratio for every operator, as a damper valve set by the air-spring pressure)" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="0.9058"/>
    <Float64 name="m_cd_ref" valueReference="53" description="Carried mass at which the damper has c_d and c_d_rebound" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="10000" start="75"/>
    <Float64 name="delta_d" valueReference="54" description="Damper leverage: the damper moves delta_d r" causality="parameter" variability="fixed" initial="exact" min="0.01" max="10" start="0.5"/>
    <Float64 name="F_c" valueReference="55" description="Linkage Coulomb friction force" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="1.033"/>
    <Float64 name="v_eps" valueReference="56" description="Velocity that regularizes sgn as tanh(v / v_eps)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.000001" max="1" start="0.004"/>
    <Float64 name="F_st" valueReference="57" description="Stribeck excess of the linkage friction: F_fr = -(F_c + F_st exp(-(r_dot / v_st)^2)) tanh(r_dot / v_eps), breakaway F_c + F_st (0: Coulomb)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="52.11"/>
    <Float64 name="v_st" valueReference="58" description="Stribeck velocity: the friction falls from F_c + F_st at rest to F_c above it" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.00001" max="10" start="0.019"/>
    <Float64 name="r_free" valueReference="59" description="Free travel either side of ride height before the buffers" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="1" start="0.046"/>
    <Float64 name="k_es" valueReference="60" description="End-stop buffer stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="100000000" start="50000"/>
    <Float64 name="d_es" valueReference="61" description="End-stop buffer damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="500"/>
    <Float64 name="a1_mr" valueReference="62" description="MR damping per ampere: d_mr = a1_mr i + a0_mr" causality="parameter" variability="fixed" initial="exact" unit="N.s/(m.A)" min="0" max="1000000" start="1600"/>
    <Float64 name="a0_mr" valueReference="63" description="MR damping at zero current" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="200"/>
    <Float64 name="b2_mr" valueReference="64" description="MR friction, quadratic: f_mr = b2_mr i^2 + b1_mr i + b0_mr" causality="parameter" variability="fixed" initial="exact" unit="N/A2" min="-100000" max="100000" start="-150"/>
    <Float64 name="b1_mr" valueReference="65" description="MR friction, linear" causality="parameter" variability="fixed" initial="exact" unit="N/A" min="-100000" max="100000" start="700"/>
    <Float64 name="b0_mr" valueReference="66" description="MR friction at zero current" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="10"/>
    <Float64 name="i_max" valueReference="67" description="Largest MR current" causality="parameter" variability="fixed" initial="exact" unit="A" min="0" max="100" start="1.5"/>
    <Float64 name="k_mr" valueReference="68" description="MR current driver gain: t_mr i' + i = k_mr u_mr" causality="parameter" variability="fixed" initial="exact" unit="A/V" min="0" max="100" start="0.5"/>
    <Float64 name="t_mr" valueReference="69" description="MR current driver time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.015"/>
    <Float64 name="u_mr_max" valueReference="70" description="Largest MR control voltage (u_mr is clamped to [0, u_mr_max])" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="5"/>
    <Float64 name="R" valueReference="71" description="Gas constant of air" causality="parameter" variability="fixed" initial="exact" unit="J/(kg.K)" min="1" max="10000" start="287"/>
    <Float64 name="T_0" valueReference="72" description="Air temperature" causality="parameter" variability="fixed" initial="exact" unit="K" min="1" max="10000" start="293.15"/>
    <Float64 name="kappa" valueReference="73" description="Isentropic exponent of the orifice flow" causality="parameter" variability="fixed" initial="exact" min="1.01" max="2" start="1.4"/>
    <Float64 name="p_s" valueReference="74" description="Supply pressure (absolute)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="100000000" start="800000"/>
    <Float64 name="A_max" valueReference="75" description="Largest valve effective area" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" max="1" start="0.00002"/>
    <Float64 name="u_max" valueReference="76" description="Largest valve control voltage (u_I, u_E are clamped to [0, u_max])" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="10"/>
    <Float64 name="k_I" valueReference="77" description="Inlet valve gain: t_I A_I' + A_I = k_I u_I" causality="parameter" variability="fixed" initial="exact" unit="m2/V" min="0" max="1" start="0.0000020000000000000003"/>
    <Float64 name="k_E" valueReference="78" description="Exhaust valve gain: t_E A_E' + A_E = k_E u_E" causality="parameter" variability="fixed" initial="exact" unit="m2/V" min="0" max="1" start="0.0000020000000000000003"/>
    <Float64 name="t_I" valueReference="79" description="Inlet valve time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.01"/>
    <Float64 name="t_E" valueReference="80" description="Exhaust valve time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0.01"/>
    <Float64 name="r_0" valueReference="81" description="Initial deflection from ride height (free-decay tests)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-0.2" max="0.2" start="0"/>
    <Float64 name="internalStep" valueReference="82" description="Internal RK4 step: 0 (default) chooses the substeps automatically from the stability limit of these parameters and an error estimate; a positive value fixes the longest substep (each communication step is split evenly)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="0.01" start="0"/>
    <Float64 name="p_as0" valueReference="83" description="Static air spring pressure carrying seat and operator at ride height" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Pa"/>
    <Float64 name="m_carried" valueReference="84" description="Mass the seat suspension carries, m_1 + m_supported: the floor carries its weight through F_base (a cab model's static load from the seat)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="m_supported" valueReference="85" description="Body mass supported by the seat (m_2 + m_3 + m_4 + m_5, scaled)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="stableStep" valueReference="86" description="Longest RK4 step that is stable on every mode of the plant linearized at its stiffest (friction slope (F_c + F_st) / v_eps and MR damper at zero velocity, end-stops engaged); internalStep = 0 uses 0.9 of it at most" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="f_n" valueReference="87" description="Linearized natural frequency of the seat with the body as a rigid load" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
  </ModelVariables>
  <ModelStructure>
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
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies="0 1"/>
    <Output valueReference="26" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies="28 29 30 31 32 33 34 43 44 45 46 47 48 49 59 60 81"/>
    <InitialUnknown valueReference="6" dependencies="1"/>
    <InitialUnknown valueReference="7" dependencies="0 81"/>
    <InitialUnknown valueReference="8" dependencies="81"/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies="28 29 30 31 32 33 34 43 44 45 46 47 48 49 81"/>
    <InitialUnknown valueReference="11" dependencies="28 29 30 31 32 33 34 43 44 45 46 47 48 49 81"/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="18" dependencies="28 29 30 31 32 33 34 43 44 45 46 47 48 49 59 60 81"/>
    <InitialUnknown valueReference="19" dependencies="1 27 28 29 30 31 32 33 34 43 44 45 46 47 48 49 59 60 81"/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies=""/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="25" dependencies="28 29 30 31 32 33 34 43 44 45 46 47 48 49 59 60 81"/>
    <InitialUnknown valueReference="26" dependencies="27"/>
    <InitialUnknown valueReference="83" dependencies="28 29 30 31 32 33 34 43 44 45 48"/>
    <InitialUnknown valueReference="84" dependencies="28 29 30 31 32 33 34"/>
    <InitialUnknown valueReference="85" dependencies="28 29 31 32 33 34"/>
    <InitialUnknown valueReference="86" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 59 60 61 62 63 64 65 66 67 69 71 72 73 75 79 80"/>
    <InitialUnknown valueReference="87" dependencies="28 29 30 31 32 33 34 43 44 45 46 47 48 49"/>
  </ModelStructure>
</fmiModelDescription>
