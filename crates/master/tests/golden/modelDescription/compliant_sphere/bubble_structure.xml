<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bubble_structure (compliant_sphere)" guid="{0f58565b-43ab-de2e-6ad8-47470200f2e1}" description="Axisymmetric linear-elastic finite elements (4-node quads, consistent mass, Newmark): M u&apos;&apos; + K u = R(p); scene compliant_sphere" generationTool="bubble-cosim 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="bubble_structure" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors (always reported)"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Steps the model could not complete"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance is unusable"/>
    <Category name="logAll" description="Everything, including per-call tracing"/>
    <Category name="logStructure" description="Structure model messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.5" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="p_inf" valueReference="1" description="ambient pressure: static preload and the pressure at rest" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="steel.density" valueReference="2" description="density" causality="parameter" variability="fixed">
      <Real unit="1" start="63.969713454249415"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="steel.youngs_modulus" valueReference="3" description="Young&apos;s modulus" causality="parameter" variability="fixed">
      <Real unit="1" start="10000.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="steel.poisson_ratio" valueReference="4" description="Poisson&apos;s ratio" causality="parameter" variability="fixed">
      <Real unit="1" start="0.3"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="newmark.rho_inf" valueReference="5" description="generalised-alpha spectral radius at infinite frequency" causality="parameter" variability="fixed">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="p[1]" valueReference="100000" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="p[2]" valueReference="100001" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="p[3]" valueReference="100002" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="p[4]" valueReference="100003" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="p[5]" valueReference="100004" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="p[6]" valueReference="100005" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="p[7]" valueReference="100006" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="p[8]" valueReference="100007" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="p[9]" valueReference="100008" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="p[10]" valueReference="100009" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="p[11]" valueReference="100010" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="p[12]" valueReference="100011" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="p[13]" valueReference="100012" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="p[14]" valueReference="100013" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="p[15]" valueReference="100014" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="p[16]" valueReference="100015" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="p[17]" valueReference="100016" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="p[18]" valueReference="100017" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="p[19]" valueReference="100018" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="p[20]" valueReference="100019" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="p[21]" valueReference="100020" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="p[22]" valueReference="100021" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="p[23]" valueReference="100022" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="p[24]" valueReference="100023" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="p[25]" valueReference="100024" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="p[26]" valueReference="100025" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="p[27]" valueReference="100026" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="p[28]" valueReference="100027" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="p[29]" valueReference="100028" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="p[30]" valueReference="100029" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="p[31]" valueReference="100030" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="p[32]" valueReference="100031" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="p[33]" valueReference="100032" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="p[34]" valueReference="100033" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="p[35]" valueReference="100034" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="p[36]" valueReference="100035" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="p[37]" valueReference="100036" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="p[38]" valueReference="100037" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="p[39]" valueReference="100038" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="p[40]" valueReference="100039" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="p[41]" valueReference="100040" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="p[42]" valueReference="100041" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="p[43]" valueReference="100042" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="p[44]" valueReference="100043" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="p[45]" valueReference="100044" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="p[46]" valueReference="100045" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="p[47]" valueReference="100046" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="p[48]" valueReference="100047" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="p[49]" valueReference="100048" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="p[50]" valueReference="100049" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="p[51]" valueReference="100050" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="p[52]" valueReference="100051" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="p[53]" valueReference="100052" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="p[54]" valueReference="100053" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="p[55]" valueReference="100054" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="p[56]" valueReference="100055" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="p[57]" valueReference="100056" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="p[58]" valueReference="100057" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="p[59]" valueReference="100058" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="p[60]" valueReference="100059" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="p[61]" valueReference="100060" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="vn[1]" valueReference="200000" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="vn[2]" valueReference="200001" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="vn[3]" valueReference="200002" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="vn[4]" valueReference="200003" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="vn[5]" valueReference="200004" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="vn[6]" valueReference="200005" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="vn[7]" valueReference="200006" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="vn[8]" valueReference="200007" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="vn[9]" valueReference="200008" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="vn[10]" valueReference="200009" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="vn[11]" valueReference="200010" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="vn[12]" valueReference="200011" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="vn[13]" valueReference="200012" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="vn[14]" valueReference="200013" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="vn[15]" valueReference="200014" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="vn[16]" valueReference="200015" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="vn[17]" valueReference="200016" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="vn[18]" valueReference="200017" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="vn[19]" valueReference="200018" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="vn[20]" valueReference="200019" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="vn[21]" valueReference="200020" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="vn[22]" valueReference="200021" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="vn[23]" valueReference="200022" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="vn[24]" valueReference="200023" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="vn[25]" valueReference="200024" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="vn[26]" valueReference="200025" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="vn[27]" valueReference="200026" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="vn[28]" valueReference="200027" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="vn[29]" valueReference="200028" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="vn[30]" valueReference="200029" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="vn[31]" valueReference="200030" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="vn[32]" valueReference="200031" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="vn[33]" valueReference="200032" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="vn[34]" valueReference="200033" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="vn[35]" valueReference="200034" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="vn[36]" valueReference="200035" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="vn[37]" valueReference="200036" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="vn[38]" valueReference="200037" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="vn[39]" valueReference="200038" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="vn[40]" valueReference="200039" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="vn[41]" valueReference="200040" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="vn[42]" valueReference="200041" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="vn[43]" valueReference="200042" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="vn[44]" valueReference="200043" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="vn[45]" valueReference="200044" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="vn[46]" valueReference="200045" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="vn[47]" valueReference="200046" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="vn[48]" valueReference="200047" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="vn[49]" valueReference="200048" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="vn[50]" valueReference="200049" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="vn[51]" valueReference="200050" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="vn[52]" valueReference="200051" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="vn[53]" valueReference="200052" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="vn[54]" valueReference="200053" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="vn[55]" valueReference="200054" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="vn[56]" valueReference="200055" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="vn[57]" valueReference="200056" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="vn[58]" valueReference="200057" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="vn[59]" valueReference="200058" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="vn[60]" valueReference="200059" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="vn[61]" valueReference="200060" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="un[1]" valueReference="300000" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="un[2]" valueReference="300001" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="un[3]" valueReference="300002" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="un[4]" valueReference="300003" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="un[5]" valueReference="300004" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="un[6]" valueReference="300005" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="un[7]" valueReference="300006" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="un[8]" valueReference="300007" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="un[9]" valueReference="300008" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="un[10]" valueReference="300009" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="un[11]" valueReference="300010" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="un[12]" valueReference="300011" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="un[13]" valueReference="300012" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="un[14]" valueReference="300013" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="un[15]" valueReference="300014" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="un[16]" valueReference="300015" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="un[17]" valueReference="300016" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="un[18]" valueReference="300017" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="un[19]" valueReference="300018" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="un[20]" valueReference="300019" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="un[21]" valueReference="300020" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="un[22]" valueReference="300021" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="un[23]" valueReference="300022" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="un[24]" valueReference="300023" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="un[25]" valueReference="300024" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="un[26]" valueReference="300025" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="un[27]" valueReference="300026" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="un[28]" valueReference="300027" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="un[29]" valueReference="300028" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="un[30]" valueReference="300029" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="un[31]" valueReference="300030" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="un[32]" valueReference="300031" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="un[33]" valueReference="300032" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="un[34]" valueReference="300033" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="un[35]" valueReference="300034" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="un[36]" valueReference="300035" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="un[37]" valueReference="300036" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="un[38]" valueReference="300037" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="un[39]" valueReference="300038" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="un[40]" valueReference="300039" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="un[41]" valueReference="300040" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="un[42]" valueReference="300041" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="un[43]" valueReference="300042" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="un[44]" valueReference="300043" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="un[45]" valueReference="300044" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="un[46]" valueReference="300045" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="un[47]" valueReference="300046" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="un[48]" valueReference="300047" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="un[49]" valueReference="300048" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="un[50]" valueReference="300049" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="un[51]" valueReference="300050" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="un[52]" valueReference="300051" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="un[53]" valueReference="300052" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="un[54]" valueReference="300053" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="un[55]" valueReference="300054" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="un[56]" valueReference="300055" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="un[57]" valueReference="300056" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="un[58]" valueReference="300057" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="un[59]" valueReference="300058" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="un[60]" valueReference="300059" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="un[61]" valueReference="300060" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="vn_north" valueReference="1000" description="normal velocity of interface node 1 (axis / north pole), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="un_north" valueReference="1001" description="normal displacement of interface node 1, preload included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="vn_south" valueReference="1002" description="normal velocity of the last interface node (south pole / wall edge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="un_south" valueReference="1003" description="normal displacement of the last interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="strain_energy" valueReference="1004" description="strain energy of the whole body (2 pi x per radian)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="kinetic_energy" valueReference="1005" description="kinetic energy of the whole body" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="dt_next" valueReference="1006" description="always 0: the implicit Newmark integrator has no step preference" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="un_preload_north" valueReference="1007" description="static preload displacement of node 1 under p_inf" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="r_if[1]" valueReference="400000" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="r_if[2]" valueReference="400001" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="r_if[3]" valueReference="400002" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="r_if[4]" valueReference="400003" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="r_if[5]" valueReference="400004" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="r_if[6]" valueReference="400005" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="r_if[7]" valueReference="400006" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="r_if[8]" valueReference="400007" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="r_if[9]" valueReference="400008" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="r_if[10]" valueReference="400009" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="r_if[11]" valueReference="400010" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="r_if[12]" valueReference="400011" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="r_if[13]" valueReference="400012" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="r_if[14]" valueReference="400013" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="r_if[15]" valueReference="400014" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="r_if[16]" valueReference="400015" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="r_if[17]" valueReference="400016" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="r_if[18]" valueReference="400017" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="r_if[19]" valueReference="400018" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="r_if[20]" valueReference="400019" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="r_if[21]" valueReference="400020" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="r_if[22]" valueReference="400021" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="r_if[23]" valueReference="400022" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="r_if[24]" valueReference="400023" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="r_if[25]" valueReference="400024" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="r_if[26]" valueReference="400025" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="r_if[27]" valueReference="400026" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="r_if[28]" valueReference="400027" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="r_if[29]" valueReference="400028" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="r_if[30]" valueReference="400029" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="r_if[31]" valueReference="400030" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="r_if[32]" valueReference="400031" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="r_if[33]" valueReference="400032" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="r_if[34]" valueReference="400033" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="r_if[35]" valueReference="400034" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="r_if[36]" valueReference="400035" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="r_if[37]" valueReference="400036" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="r_if[38]" valueReference="400037" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="r_if[39]" valueReference="400038" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="r_if[40]" valueReference="400039" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="r_if[41]" valueReference="400040" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="r_if[42]" valueReference="400041" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="r_if[43]" valueReference="400042" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="r_if[44]" valueReference="400043" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="r_if[45]" valueReference="400044" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="r_if[46]" valueReference="400045" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="r_if[47]" valueReference="400046" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="r_if[48]" valueReference="400047" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="r_if[49]" valueReference="400048" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="r_if[50]" valueReference="400049" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="r_if[51]" valueReference="400050" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="r_if[52]" valueReference="400051" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="r_if[53]" valueReference="400052" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="r_if[54]" valueReference="400053" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="r_if[55]" valueReference="400054" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="r_if[56]" valueReference="400055" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="r_if[57]" valueReference="400056" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="r_if[58]" valueReference="400057" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="r_if[59]" valueReference="400058" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="r_if[60]" valueReference="400059" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="r_if[61]" valueReference="400060" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="z_if[1]" valueReference="500000" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="z_if[2]" valueReference="500001" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="z_if[3]" valueReference="500002" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="z_if[4]" valueReference="500003" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="z_if[5]" valueReference="500004" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="z_if[6]" valueReference="500005" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="z_if[7]" valueReference="500006" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="z_if[8]" valueReference="500007" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="z_if[9]" valueReference="500008" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="z_if[10]" valueReference="500009" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="z_if[11]" valueReference="500010" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="z_if[12]" valueReference="500011" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="z_if[13]" valueReference="500012" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="z_if[14]" valueReference="500013" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="z_if[15]" valueReference="500014" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="z_if[16]" valueReference="500015" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="z_if[17]" valueReference="500016" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="z_if[18]" valueReference="500017" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="z_if[19]" valueReference="500018" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="z_if[20]" valueReference="500019" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="z_if[21]" valueReference="500020" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="z_if[22]" valueReference="500021" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="z_if[23]" valueReference="500022" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="z_if[24]" valueReference="500023" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="z_if[25]" valueReference="500024" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="z_if[26]" valueReference="500025" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="z_if[27]" valueReference="500026" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="z_if[28]" valueReference="500027" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="z_if[29]" valueReference="500028" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="z_if[30]" valueReference="500029" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="z_if[31]" valueReference="500030" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="z_if[32]" valueReference="500031" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="z_if[33]" valueReference="500032" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="z_if[34]" valueReference="500033" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="z_if[35]" valueReference="500034" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="z_if[36]" valueReference="500035" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="z_if[37]" valueReference="500036" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="z_if[38]" valueReference="500037" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="z_if[39]" valueReference="500038" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="z_if[40]" valueReference="500039" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="z_if[41]" valueReference="500040" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="z_if[42]" valueReference="500041" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="z_if[43]" valueReference="500042" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="z_if[44]" valueReference="500043" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="z_if[45]" valueReference="500044" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="z_if[46]" valueReference="500045" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="z_if[47]" valueReference="500046" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="z_if[48]" valueReference="500047" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="z_if[49]" valueReference="500048" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="z_if[50]" valueReference="500049" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="z_if[51]" valueReference="500050" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="z_if[52]" valueReference="500051" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="z_if[53]" valueReference="500052" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="z_if[54]" valueReference="500053" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="z_if[55]" valueReference="500054" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="z_if[56]" valueReference="500055" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="z_if[57]" valueReference="500056" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="z_if[58]" valueReference="500057" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="z_if[59]" valueReference="500058" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="z_if[60]" valueReference="500059" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="z_if[61]" valueReference="500060" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="m_if[1]" valueReference="600000" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="m_if[2]" valueReference="600001" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="m_if[3]" valueReference="600002" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="m_if[4]" valueReference="600003" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="m_if[5]" valueReference="600004" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="m_if[6]" valueReference="600005" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="m_if[7]" valueReference="600006" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="m_if[8]" valueReference="600007" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="m_if[9]" valueReference="600008" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="m_if[10]" valueReference="600009" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="m_if[11]" valueReference="600010" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="m_if[12]" valueReference="600011" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="m_if[13]" valueReference="600012" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="m_if[14]" valueReference="600013" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="m_if[15]" valueReference="600014" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="m_if[16]" valueReference="600015" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="m_if[17]" valueReference="600016" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="m_if[18]" valueReference="600017" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="m_if[19]" valueReference="600018" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="m_if[20]" valueReference="600019" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="m_if[21]" valueReference="600020" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="m_if[22]" valueReference="600021" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="m_if[23]" valueReference="600022" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="m_if[24]" valueReference="600023" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="m_if[25]" valueReference="600024" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="m_if[26]" valueReference="600025" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="m_if[27]" valueReference="600026" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="m_if[28]" valueReference="600027" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="m_if[29]" valueReference="600028" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="m_if[30]" valueReference="600029" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="m_if[31]" valueReference="600030" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="m_if[32]" valueReference="600031" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="m_if[33]" valueReference="600032" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="m_if[34]" valueReference="600033" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="m_if[35]" valueReference="600034" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="m_if[36]" valueReference="600035" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="m_if[37]" valueReference="600036" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="m_if[38]" valueReference="600037" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="m_if[39]" valueReference="600038" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="m_if[40]" valueReference="600039" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="m_if[41]" valueReference="600040" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="m_if[42]" valueReference="600041" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="m_if[43]" valueReference="600042" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="m_if[44]" valueReference="600043" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="m_if[45]" valueReference="600044" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="m_if[46]" valueReference="600045" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="m_if[47]" valueReference="600046" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="m_if[48]" valueReference="600047" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="m_if[49]" valueReference="600048" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="m_if[50]" valueReference="600049" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="m_if[51]" valueReference="600050" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="m_if[52]" valueReference="600051" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="m_if[53]" valueReference="600052" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="m_if[54]" valueReference="600053" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="m_if[55]" valueReference="600054" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="m_if[56]" valueReference="600055" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="m_if[57]" valueReference="600056" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="m_if[58]" valueReference="600057" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="m_if[59]" valueReference="600058" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="m_if[60]" valueReference="600059" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="m_if[61]" valueReference="600060" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="von_mises[1]" valueReference="700000" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="von_mises[2]" valueReference="700001" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="von_mises[3]" valueReference="700002" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="von_mises[4]" valueReference="700003" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="von_mises[5]" valueReference="700004" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="von_mises[6]" valueReference="700005" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="von_mises[7]" valueReference="700006" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="von_mises[8]" valueReference="700007" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="von_mises[9]" valueReference="700008" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="von_mises[10]" valueReference="700009" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="von_mises[11]" valueReference="700010" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="von_mises[12]" valueReference="700011" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="von_mises[13]" valueReference="700012" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="von_mises[14]" valueReference="700013" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="von_mises[15]" valueReference="700014" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="von_mises[16]" valueReference="700015" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="von_mises[17]" valueReference="700016" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="von_mises[18]" valueReference="700017" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="von_mises[19]" valueReference="700018" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="von_mises[20]" valueReference="700019" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="von_mises[21]" valueReference="700020" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="von_mises[22]" valueReference="700021" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="von_mises[23]" valueReference="700022" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="von_mises[24]" valueReference="700023" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="von_mises[25]" valueReference="700024" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="von_mises[26]" valueReference="700025" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="von_mises[27]" valueReference="700026" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="von_mises[28]" valueReference="700027" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="von_mises[29]" valueReference="700028" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="von_mises[30]" valueReference="700029" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="von_mises[31]" valueReference="700030" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="von_mises[32]" valueReference="700031" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="von_mises[33]" valueReference="700032" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="von_mises[34]" valueReference="700033" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="von_mises[35]" valueReference="700034" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="von_mises[36]" valueReference="700035" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="von_mises[37]" valueReference="700036" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="von_mises[38]" valueReference="700037" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="von_mises[39]" valueReference="700038" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="von_mises[40]" valueReference="700039" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="von_mises[41]" valueReference="700040" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="von_mises[42]" valueReference="700041" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="von_mises[43]" valueReference="700042" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="von_mises[44]" valueReference="700043" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="von_mises[45]" valueReference="700044" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="von_mises[46]" valueReference="700045" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="von_mises[47]" valueReference="700046" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="von_mises[48]" valueReference="700047" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="von_mises[49]" valueReference="700048" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="von_mises[50]" valueReference="700049" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="von_mises[51]" valueReference="700050" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="von_mises[52]" valueReference="700051" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="von_mises[53]" valueReference="700052" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="von_mises[54]" valueReference="700053" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="von_mises[55]" valueReference="700054" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="von_mises[56]" valueReference="700055" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="von_mises[57]" valueReference="700056" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="von_mises[58]" valueReference="700057" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="von_mises[59]" valueReference="700058" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="von_mises[60]" valueReference="700059" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="u_r[1]" valueReference="800000" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="u_r[2]" valueReference="800001" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="u_r[3]" valueReference="800002" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="u_r[4]" valueReference="800003" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="u_r[5]" valueReference="800004" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="u_r[6]" valueReference="800005" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="u_r[7]" valueReference="800006" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="u_r[8]" valueReference="800007" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="u_r[9]" valueReference="800008" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="u_r[10]" valueReference="800009" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="u_r[11]" valueReference="800010" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="u_r[12]" valueReference="800011" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="u_r[13]" valueReference="800012" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="u_r[14]" valueReference="800013" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="u_r[15]" valueReference="800014" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="u_r[16]" valueReference="800015" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="u_r[17]" valueReference="800016" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="u_r[18]" valueReference="800017" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="u_r[19]" valueReference="800018" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="u_r[20]" valueReference="800019" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="u_r[21]" valueReference="800020" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="u_r[22]" valueReference="800021" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="u_r[23]" valueReference="800022" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="u_r[24]" valueReference="800023" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="u_r[25]" valueReference="800024" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="u_r[26]" valueReference="800025" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="u_r[27]" valueReference="800026" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="u_r[28]" valueReference="800027" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="u_r[29]" valueReference="800028" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="u_r[30]" valueReference="800029" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="u_r[31]" valueReference="800030" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="u_r[32]" valueReference="800031" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="u_r[33]" valueReference="800032" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="u_r[34]" valueReference="800033" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="u_r[35]" valueReference="800034" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="u_r[36]" valueReference="800035" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="u_r[37]" valueReference="800036" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="u_r[38]" valueReference="800037" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="u_r[39]" valueReference="800038" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="u_r[40]" valueReference="800039" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="u_r[41]" valueReference="800040" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="u_r[42]" valueReference="800041" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="u_r[43]" valueReference="800042" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="u_r[44]" valueReference="800043" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="u_r[45]" valueReference="800044" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="u_r[46]" valueReference="800045" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="u_r[47]" valueReference="800046" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="u_r[48]" valueReference="800047" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="u_r[49]" valueReference="800048" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="u_r[50]" valueReference="800049" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="u_r[51]" valueReference="800050" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="u_r[52]" valueReference="800051" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="u_r[53]" valueReference="800052" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="u_r[54]" valueReference="800053" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="u_r[55]" valueReference="800054" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="u_r[56]" valueReference="800055" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="u_r[57]" valueReference="800056" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="u_r[58]" valueReference="800057" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="u_r[59]" valueReference="800058" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="u_r[60]" valueReference="800059" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="u_r[61]" valueReference="800060" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="u_r[62]" valueReference="800061" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="u_r[63]" valueReference="800062" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="u_r[64]" valueReference="800063" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="u_r[65]" valueReference="800064" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="u_r[66]" valueReference="800065" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="u_r[67]" valueReference="800066" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="u_r[68]" valueReference="800067" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="u_r[69]" valueReference="800068" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="u_r[70]" valueReference="800069" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="u_r[71]" valueReference="800070" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="u_r[72]" valueReference="800071" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="u_r[73]" valueReference="800072" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="u_r[74]" valueReference="800073" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="u_r[75]" valueReference="800074" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="u_r[76]" valueReference="800075" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="u_r[77]" valueReference="800076" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="u_r[78]" valueReference="800077" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="u_r[79]" valueReference="800078" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="u_r[80]" valueReference="800079" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="u_r[81]" valueReference="800080" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="u_r[82]" valueReference="800081" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="u_r[83]" valueReference="800082" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="u_r[84]" valueReference="800083" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="u_r[85]" valueReference="800084" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="u_r[86]" valueReference="800085" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="u_r[87]" valueReference="800086" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="u_r[88]" valueReference="800087" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="u_r[89]" valueReference="800088" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="u_r[90]" valueReference="800089" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="u_r[91]" valueReference="800090" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="u_r[92]" valueReference="800091" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="u_r[93]" valueReference="800092" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="u_r[94]" valueReference="800093" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="u_r[95]" valueReference="800094" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="u_r[96]" valueReference="800095" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="u_r[97]" valueReference="800096" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="u_r[98]" valueReference="800097" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="u_r[99]" valueReference="800098" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="u_r[100]" valueReference="800099" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="u_r[101]" valueReference="800100" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="u_r[102]" valueReference="800101" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="u_r[103]" valueReference="800102" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="u_r[104]" valueReference="800103" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="u_r[105]" valueReference="800104" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="u_r[106]" valueReference="800105" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="u_r[107]" valueReference="800106" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="u_r[108]" valueReference="800107" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="u_r[109]" valueReference="800108" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="u_r[110]" valueReference="800109" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="u_r[111]" valueReference="800110" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="u_r[112]" valueReference="800111" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="u_r[113]" valueReference="800112" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="u_r[114]" valueReference="800113" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="u_r[115]" valueReference="800114" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="u_r[116]" valueReference="800115" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="u_r[117]" valueReference="800116" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="u_r[118]" valueReference="800117" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="u_r[119]" valueReference="800118" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="u_r[120]" valueReference="800119" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="u_r[121]" valueReference="800120" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="u_r[122]" valueReference="800121" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="u_z[1]" valueReference="900000" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="u_z[2]" valueReference="900001" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="u_z[3]" valueReference="900002" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="u_z[4]" valueReference="900003" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="u_z[5]" valueReference="900004" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="u_z[6]" valueReference="900005" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="u_z[7]" valueReference="900006" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="u_z[8]" valueReference="900007" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="u_z[9]" valueReference="900008" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="u_z[10]" valueReference="900009" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="u_z[11]" valueReference="900010" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="u_z[12]" valueReference="900011" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="u_z[13]" valueReference="900012" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="u_z[14]" valueReference="900013" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="u_z[15]" valueReference="900014" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="u_z[16]" valueReference="900015" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="u_z[17]" valueReference="900016" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="u_z[18]" valueReference="900017" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="u_z[19]" valueReference="900018" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="u_z[20]" valueReference="900019" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="u_z[21]" valueReference="900020" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="u_z[22]" valueReference="900021" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="u_z[23]" valueReference="900022" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="u_z[24]" valueReference="900023" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="u_z[25]" valueReference="900024" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="u_z[26]" valueReference="900025" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="u_z[27]" valueReference="900026" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="u_z[28]" valueReference="900027" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="u_z[29]" valueReference="900028" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="u_z[30]" valueReference="900029" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="u_z[31]" valueReference="900030" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="u_z[32]" valueReference="900031" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="u_z[33]" valueReference="900032" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="u_z[34]" valueReference="900033" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="u_z[35]" valueReference="900034" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="u_z[36]" valueReference="900035" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="u_z[37]" valueReference="900036" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="u_z[38]" valueReference="900037" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="u_z[39]" valueReference="900038" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="u_z[40]" valueReference="900039" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="u_z[41]" valueReference="900040" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="u_z[42]" valueReference="900041" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="u_z[43]" valueReference="900042" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="u_z[44]" valueReference="900043" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="u_z[45]" valueReference="900044" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="u_z[46]" valueReference="900045" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="u_z[47]" valueReference="900046" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="u_z[48]" valueReference="900047" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="u_z[49]" valueReference="900048" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="u_z[50]" valueReference="900049" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="u_z[51]" valueReference="900050" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="u_z[52]" valueReference="900051" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="u_z[53]" valueReference="900052" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="u_z[54]" valueReference="900053" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="u_z[55]" valueReference="900054" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="u_z[56]" valueReference="900055" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="u_z[57]" valueReference="900056" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="u_z[58]" valueReference="900057" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="u_z[59]" valueReference="900058" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="u_z[60]" valueReference="900059" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="u_z[61]" valueReference="900060" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="u_z[62]" valueReference="900061" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="u_z[63]" valueReference="900062" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="u_z[64]" valueReference="900063" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="u_z[65]" valueReference="900064" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="u_z[66]" valueReference="900065" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="u_z[67]" valueReference="900066" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="u_z[68]" valueReference="900067" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="u_z[69]" valueReference="900068" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="u_z[70]" valueReference="900069" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="u_z[71]" valueReference="900070" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="u_z[72]" valueReference="900071" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="u_z[73]" valueReference="900072" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="u_z[74]" valueReference="900073" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="u_z[75]" valueReference="900074" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="u_z[76]" valueReference="900075" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="u_z[77]" valueReference="900076" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="u_z[78]" valueReference="900077" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="u_z[79]" valueReference="900078" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="u_z[80]" valueReference="900079" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="u_z[81]" valueReference="900080" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="u_z[82]" valueReference="900081" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="u_z[83]" valueReference="900082" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="u_z[84]" valueReference="900083" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="u_z[85]" valueReference="900084" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="u_z[86]" valueReference="900085" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="u_z[87]" valueReference="900086" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="u_z[88]" valueReference="900087" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="u_z[89]" valueReference="900088" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="u_z[90]" valueReference="900089" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="u_z[91]" valueReference="900090" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="u_z[92]" valueReference="900091" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="u_z[93]" valueReference="900092" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="u_z[94]" valueReference="900093" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="u_z[95]" valueReference="900094" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="u_z[96]" valueReference="900095" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="u_z[97]" valueReference="900096" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="u_z[98]" valueReference="900097" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="u_z[99]" valueReference="900098" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="u_z[100]" valueReference="900099" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="u_z[101]" valueReference="900100" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="u_z[102]" valueReference="900101" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="u_z[103]" valueReference="900102" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="u_z[104]" valueReference="900103" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="u_z[105]" valueReference="900104" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="u_z[106]" valueReference="900105" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="u_z[107]" valueReference="900106" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="u_z[108]" valueReference="900107" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="u_z[109]" valueReference="900108" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="u_z[110]" valueReference="900109" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="u_z[111]" valueReference="900110" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="u_z[112]" valueReference="900111" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="u_z[113]" valueReference="900112" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="u_z[114]" valueReference="900113" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="u_z[115]" valueReference="900114" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="u_z[116]" valueReference="900115" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="u_z[117]" valueReference="900116" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="u_z[118]" valueReference="900117" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="u_z[119]" valueReference="900118" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="u_z[120]" valueReference="900119" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="u_z[121]" valueReference="900120" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="u_z[122]" valueReference="900121" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="step_jacobian" valueReference="3000" description="true: fmi2GetDirectionalDerivative answers d vn[i] / d p[j] of the communication step just taken (the outputs after the step, the inputs held over it); false (the default, FMI 2.0): the derivative at one communication point, zero (an input acts only through the next step, so no output depends on an input)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
