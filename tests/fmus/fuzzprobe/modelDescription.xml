<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FuzzProbe" guid="{3f0c9d4e-fuzz-probe-1}"
    description="Test FMU for the fuzzer's negative controls: keeps every rule of the fuzzer's oracle; fuzzprobe.c built with a FAULT_ flag breaks one"
    generationTool="seat-vibration-fmu tests" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FuzzProbe" canHandleVariableCommunicationStepSize="true"
      canInterpolateInputs="false" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true"
      canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous" description="Input y follows"><Real start="0" min="-1" max="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="exact" description="y' = (u - y) / T"><Real start="0" min="-1" max="1"/></ScalarVariable>
    <ScalarVariable name="T" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Time constant"><Real start="0.1" min="0.001" max="100"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0" causality="output" variability="discrete" initial="exact" description="Steps taken"><Integer start="0" min="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
