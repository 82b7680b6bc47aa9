<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SeatPlant" guid="{61e2e20d-c7e2-13fa-b7de-02c21088f6cd}" description="Seated operator (ISO 5982-type 4-mass body) on a scissor-linkage seat with air spring, damper, friction and end-stops" author="seat-vibration-fmu contributors" version="0.1.0" generationTool="fmu-src 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SeatPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="q_s" valueReference="0" description="Cabin floor (suspension base) displacement" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_s" valueReference="1" description="Cabin floor velocity" causality="input" variability="continuous">
      <Real unit="m/s" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u_mr" valueReference="2" description="MR damper control voltage, held over each step (semi-active seat; the passive seat ignores it)" causality="input" variability="discrete">
      <Real unit="V" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u_I" valueReference="3" description="Inlet valve control voltage, held over each step (active seat; the passive seat ignores it)" causality="input" variability="discrete">
      <Real unit="V" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u_E" valueReference="4" description="Exhaust valve control voltage, held over each step (active seat; the passive seat ignores it)" causality="input" variability="discrete">
      <Real unit="V" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_1" valueReference="5" description="Seat acceleration (the seat accelerometer)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="v_1" valueReference="6" description="Seat velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="q_1" valueReference="7" description="Seat displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="8" description="Suspension deflection q_1 - q_s (0 at ride height)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="r_dot" valueReference="9" description="Suspension deflection rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="p_as" valueReference="10" description="Air spring absolute pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" min="0" max="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="F_s" valueReference="11" description="Air spring element force over its static value, A_ef (p_as - p_as0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-10000000" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="i_mr" valueReference="12" description="MR damper current (0 but for the semi-active seat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="A" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="a_2" valueReference="13" description="Pelvis and thighs acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="a_3" valueReference="14" description="Viscera acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="a_4" valueReference="15" description="Upper torso acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="a_5" valueReference="16" description="Head and neck acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="F_d" valueReference="17" description="Damper element force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-10000000" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="F_sz" valueReference="18" description="Total suspension force on the seat (spring, damper, friction, end-stops)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-10000000" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="E_mech" valueReference="19" description="Mechanical energy of seat and body (kinetic, links, closed air spring, buffers); with the floor at rest it can only decrease (the active seat's open spring is not counted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" min="-1000000000" max="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="A_Iv" valueReference="20" description="Inlet valve effective area in effect (active seat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="A_Ev" valueReference="21" description="Exhaust valve effective area in effect (active seat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="mdot_I" valueReference="22" description="Air mass flow into the spring (active seat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="mdot_E" valueReference="23" description="Air mass flow out of the spring (active seat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="substeps" valueReference="24" description="RK4 substeps the last communication step took (0 before the first step): what internalStep = 0 chose for it" causality="output" variability="discrete" initial="calculated">
      <Real min="0" max="20000"/>
    </ScalarVariable>
    <ScalarVariable name="F_base" valueReference="25" description="Vertical force of the seat on the cabin floor at its mounting, positive up: the reaction to F_sz plus the weight the suspension carries, so -g m_carried at rest. It depends directly on q_s and v_s (through the deflection and its rate): connect it to a cab model's seat force input" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="seatKind" valueReference="26" description="The seat kind this plant runs (the suspension parameter): connect it to a controller's seatKind, which warns about a plant of another kind" causality="output" variability="discrete" initial="calculated">
      <Real min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="suspension" valueReference="27" description="Seat kind: 1 passive, 2 semi-active (MR damper), 3 active (valves on the air spring)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bodyMass" valueReference="28" description="Operator body mass; every body coefficient is scaled by bodyMass / bodyMassRef" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="250" start="75"/>
    </ScalarVariable>
    <ScalarVariable name="bodyMassRef" valueReference="29" description="Body mass that m_2..m_5, c_ij, d_ij describe" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="250" start="75"/>
    </ScalarVariable>
    <ScalarVariable name="m_1" valueReference="30" description="Suspended seat mass (frame, cushion base)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="500" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="m_2" valueReference="31" description="Pelvis and thighs mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="250" start="27"/>
    </ScalarVariable>
    <ScalarVariable name="m_3" valueReference="32" description="Viscera mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="250" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="m_4" valueReference="33" description="Upper torso mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="250" start="17"/>
    </ScalarVariable>
    <ScalarVariable name="m_5" valueReference="34" description="Head and neck mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="250" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="c_12" valueReference="35" description="Cushion / buttocks stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="100000000" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="c_23" valueReference="36" description="Pelvis-viscera stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="100000000" start="60000"/>
    </ScalarVariable>
    <ScalarVariable name="c_24" valueReference="37" description="Pelvis-torso stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="100000000" start="30000"/>
    </ScalarVariable>
    <ScalarVariable name="c_45" valueReference="38" description="Torso-head stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="100000000" start="90000"/>
    </ScalarVariable>
    <ScalarVariable name="d_12" valueReference="39" description="Cushion / buttocks damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="1500"/>
    </ScalarVariable>
    <ScalarVariable name="d_23" valueReference="40" description="Pelvis-viscera damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="700"/>
    </ScalarVariable>
    <ScalarVariable name="d_24" valueReference="41" description="Pelvis-torso damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="1200"/>
    </ScalarVariable>
    <ScalarVariable name="d_45" valueReference="42" description="Torso-head damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="400"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="43" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="A_ef" valueReference="44" description="Air spring effective area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0.00001" max="1" start="0.0065"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s" valueReference="45" description="Spring leverage: the spring moves delta_s r" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.01" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="l_s0" valueReference="46" description="Air spring length at ride height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="0.09728"/>
    </ScalarVariable>
    <ScalarVariable name="V_res" valueReference="47" description="Additional fixed reservoir volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_0" valueReference="48" description="Atmospheric pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" max="10000000" start="101325"/>
    </ScalarVariable>
    <ScalarVariable name="n_poly" valueReference="49" description="Polytropic exponent of the air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1" max="1.67" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="c_d" valueReference="50" description="Hydraulic damper coefficient at the element, compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="2676"/>
    </ScalarVariable>
    <ScalarVariable name="c_d_rebound" valueReference="51" description="Hydraulic damper coefficient at the element, rebound" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="2958"/>
    </ScalarVariable>
    <ScalarVariable name="n_cd" valueReference="52" description="Load exponent of the damper: c_d and c_d_rebound act as c (m_carried / m_cd_ref)^n_cd (0: a fixed damper; 0.5: the same damping ratio for every operator, as a damper valve set by the air-spring pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-2" max="2" start="0.9058"/>
    </ScalarVariable>
    <ScalarVariable name="m_cd_ref" valueReference="53" description="Carried mass at which the damper has c_d and c_d_rebound" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="10000" start="75"/>
    </ScalarVariable>
    <ScalarVariable name="delta_d" valueReference="54" description="Damper leverage: the damper moves delta_d r" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.01" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="F_c" valueReference="55" description="Linkage Coulomb friction force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="1.033"/>
    </ScalarVariable>
    <ScalarVariable name="v_eps" valueReference="56" description="Velocity that regularizes sgn as tanh(v / v_eps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.000001" max="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="F_st" valueReference="57" description="Stribeck excess of the linkage friction: F_fr = -(F_c + F_st exp(-(r_dot / v_st)^2)) tanh(r_dot / v_eps), breakaway F_c + F_st (0: Coulomb)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="52.11"/>
    </ScalarVariable>
    <ScalarVariable name="v_st" valueReference="58" description="Stribeck velocity: the friction falls from F_c + F_st at rest to F_c above it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.00001" max="10" start="0.019"/>
    </ScalarVariable>
    <ScalarVariable name="r_free" valueReference="59" description="Free travel either side of ride height before the buffers" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.046"/>
    </ScalarVariable>
    <ScalarVariable name="k_es" valueReference="60" description="End-stop buffer stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="100000000" start="50000"/>
    </ScalarVariable>
    <ScalarVariable name="d_es" valueReference="61" description="End-stop buffer damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="a1_mr" valueReference="62" description="MR damping per ampere: d_mr = a1_mr i + a0_mr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/(m.A)" min="0" max="1000000" start="1600"/>
    </ScalarVariable>
    <ScalarVariable name="a0_mr" valueReference="63" description="MR damping at zero current" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1000000" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="b2_mr" valueReference="64" description="MR friction, quadratic: f_mr = b2_mr i^2 + b1_mr i + b0_mr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/A2" min="-100000" max="100000" start="-150"/>
    </ScalarVariable>
    <ScalarVariable name="b1_mr" valueReference="65" description="MR friction, linear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/A" min="-100000" max="100000" start="700"/>
    </ScalarVariable>
    <ScalarVariable name="b0_mr" valueReference="66" description="MR friction at zero current" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="i_max" valueReference="67" description="Largest MR current" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A" min="0" max="100" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="k_mr" valueReference="68" description="MR current driver gain: t_mr i' + i = k_mr u_mr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/V" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="t_mr" valueReference="69" description="MR current driver time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="u_mr_max" valueReference="70" description="Largest MR control voltage (u_mr is clamped to [0, u_mr_max])" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="1000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="R" valueReference="71" description="Gas constant of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="1" max="10000" start="287"/>
    </ScalarVariable>
    <ScalarVariable name="T_0" valueReference="72" description="Air temperature" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="1" max="10000" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="kappa" valueReference="73" description="Isentropic exponent of the orifice flow" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.01" max="2" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="74" description="Supply pressure (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" max="100000000" start="800000"/>
    </ScalarVariable>
    <ScalarVariable name="A_max" valueReference="75" description="Largest valve effective area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="1" start="0.00002"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="76" description="Largest valve control voltage (u_I, u_E are clamped to [0, u_max])" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="k_I" valueReference="77" description="Inlet valve gain: t_I A_I' + A_I = k_I u_I" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/V" min="0" max="1" start="0.0000020000000000000003"/>
    </ScalarVariable>
    <ScalarVariable name="k_E" valueReference="78" description="Exhaust valve gain: t_E A_E' + A_E = k_E u_E" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/V" min="0" max="1" start="0.0000020000000000000003"/>
    </ScalarVariable>
    <ScalarVariable name="t_I" valueReference="79" description="Inlet valve time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="t_E" valueReference="80" description="Exhaust valve time constant (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="r_0" valueReference="81" description="Initial deflection from ride height (free-decay tests)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.2" max="0.2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internalStep" valueReference="82" description="Internal RK4 step: 0 (default) chooses the substeps automatically from the stability limit of these parameters and an error estimate; a positive value fixes the longest substep (each communication step is split evenly)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_as0" valueReference="83" description="Static air spring pressure carrying seat and operator at ride height" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="m_carried" valueReference="84" description="Mass the seat suspension carries, m_1 + m_supported: the floor carries its weight through F_base (a cab model's static load from the seat)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_supported" valueReference="85" description="Body mass supported by the seat (m_2 + m_3 + m_4 + m_5, scaled)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="stableStep" valueReference="86" description="Longest RK4 step that is stable on every mode of the plant linearized at its stiffest (friction slope (F_c + F_st) / v_eps and MR damper at zero velocity, end-stops engaged); internalStep = 0 uses 0.9 of it at most" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="f_n" valueReference="87" description="Linearized natural frequency of the seat with the body as a rigid load" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies="1 2"/>
      <Unknown index="27" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies="29 30 31 32 33 34 35 44 45 46 47 48 49 50 60 61 82"/>
      <Unknown index="7" dependencies="2"/>
      <Unknown index="8" dependencies="1 82"/>
      <Unknown index="9" dependencies="82"/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies="29 30 31 32 33 34 35 44 45 46 47 48 49 50 82"/>
      <Unknown index="12" dependencies="29 30 31 32 33 34 35 44 45 46 47 48 49 50 82"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies="29 30 31 32 33 34 35 44 45 46 47 48 49 50 60 61 82"/>
      <Unknown index="20" dependencies="2 28 29 30 31 32 33 34 35 44 45 46 47 48 49 50 60 61 82"/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies="29 30 31 32 33 34 35 44 45 46 47 48 49 50 60 61 82"/>
      <Unknown index="27" dependencies="28"/>
      <Unknown index="84" dependencies="29 30 31 32 33 34 35 44 45 46 49"/>
      <Unknown index="85" dependencies="29 30 31 32 33 34 35"/>
      <Unknown index="86" dependencies="29 30 32 33 34 35"/>
      <Unknown index="87" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 60 61 62 63 64 65 66 67 68 70 72 73 74 76 80 81"/>
      <Unknown index="88" dependencies="29 30 31 32 33 34 35 44 45 46 47 48 49 50"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
