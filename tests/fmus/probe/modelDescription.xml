<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HarnessProbe" guid="{7c1f6a2e-harness-probe-1}"
    description="Test FMU for the general harness (issue 14): every variable type as input and output, an enumeration, a resource file, termination and discard, no input interpolation"
    generationTool="seat-vibration-fmu tests" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HarnessProbe" canHandleVariableCommunicationStepSize="true"
      canInterpolateInputs="false" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="false"
      canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <TypeDefinitions>
    <SimpleType name="Mode">
      <Enumeration>
        <Item name="off" value="1"/>
        <Item name="slow" value="2"/>
        <Item name="fast" value="3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.25"/>
  <ModelVariables>
    <ScalarVariable name="time_out" valueReference="0" causality="output" variability="continuous" initial="calculated" description="The time of the outputs"><Real/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous" description="Input that y integrates"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="exact" description="y' = gain u, the input held over each step"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="3" causality="parameter" variability="fixed" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="discardAt" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="A step that would pass this time is discarded (negative: never)"><Real start="-1"/></ScalarVariable>
    <ScalarVariable name="counter" valueReference="0" causality="output" variability="discrete" initial="exact" description="Steps taken"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="n_in" valueReference="1" causality="input" variability="discrete"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="n_out" valueReference="2" causality="output" variability="discrete" initial="calculated" description="2 n_in"><Integer/></ScalarVariable>
    <ScalarVariable name="stopAfter" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Terminate the simulation after this many steps (0: never)"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="mode_in" valueReference="4" causality="input" variability="discrete"><Enumeration declaredType="Mode" start="1"/></ScalarVariable>
    <ScalarVariable name="mode_out" valueReference="5" causality="output" variability="discrete" initial="calculated" description="mode_in"><Enumeration declaredType="Mode"/></ScalarVariable>
    <ScalarVariable name="flag_in" valueReference="0" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="flag_out" valueReference="1" causality="output" variability="discrete" initial="calculated" description="not flag_in"><Boolean/></ScalarVariable>
    <ScalarVariable name="label_in" valueReference="0" causality="input" variability="discrete"><String start=""/></ScalarVariable>
    <ScalarVariable name="label_out" valueReference="1" causality="output" variability="discrete" initial="calculated" description="&quot;got &quot; label_in"><String/></ScalarVariable>
    <ScalarVariable name="resourceText" valueReference="2" causality="output" variability="discrete" initial="calculated" description="The first line of resources/probe.txt"><String/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="8" dependencies="7"/>
      <Unknown index="11" dependencies="10"/>
      <Unknown index="13" dependencies="12"/>
      <Unknown index="15" dependencies="14"/>
      <Unknown index="16" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies=""/>
      <Unknown index="8" dependencies="7"/>
      <Unknown index="11" dependencies="10"/>
      <Unknown index="13" dependencies="12"/>
      <Unknown index="15" dependencies="14"/>
      <Unknown index="16" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
