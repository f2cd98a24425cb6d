<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bubble_structure (shima_composite)" guid="{45394dd4-cd4b-5e69-2497-663203142422}" description="Axisymmetric linear-elastic finite elements (4-node quads, consistent mass, Newmark): M u&apos;&apos; + K u = R(p); scene shima_composite" generationTool="bubble-cosim 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
  <DefaultExperiment startTime="0.0" stopTime="1.5" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="p_inf" valueReference="1" description="ambient pressure: static preload and the pressure at rest" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="foam.density" valueReference="2" description="density" causality="parameter" variability="fixed">
      <Real unit="1" start="0.024"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="foam.youngs_modulus" valueReference="3" description="Young&apos;s modulus" causality="parameter" variability="fixed">
      <Real unit="1" start="0.118"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="foam.poisson_ratio" valueReference="4" description="Poisson&apos;s ratio" causality="parameter" variability="fixed">
      <Real unit="1" start="0.3"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="nitrile.density" valueReference="5" description="density" causality="parameter" variability="fixed">
      <Real unit="1" start="1.39"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="nitrile.youngs_modulus" valueReference="6" description="Young&apos;s modulus" causality="parameter" variability="fixed">
      <Real unit="1" start="0.325"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="nitrile.poisson_ratio" valueReference="7" description="Poisson&apos;s ratio" causality="parameter" variability="fixed">
      <Real unit="1" start="0.49"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="newmark.rho_inf" valueReference="8" description="generalised-alpha spectral radius at infinite frequency" causality="parameter" variability="fixed">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="p[1]" valueReference="100000" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="p[2]" valueReference="100001" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="p[3]" valueReference="100002" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="p[4]" valueReference="100003" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="p[5]" valueReference="100004" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="p[6]" valueReference="100005" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="p[7]" valueReference="100006" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="p[8]" valueReference="100007" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="p[9]" valueReference="100008" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="p[10]" valueReference="100009" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="p[11]" valueReference="100010" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="p[12]" valueReference="100011" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="p[13]" valueReference="100012" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="p[14]" valueReference="100013" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="p[15]" valueReference="100014" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="p[16]" valueReference="100015" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="p[17]" valueReference="100016" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="p[18]" valueReference="100017" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="p[19]" valueReference="100018" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="p[20]" valueReference="100019" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="p[21]" valueReference="100020" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="p[22]" valueReference="100021" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="p[23]" valueReference="100022" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="p[24]" valueReference="100023" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="p[25]" valueReference="100024" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="p[26]" valueReference="100025" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="p[27]" valueReference="100026" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="p[28]" valueReference="100027" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="p[29]" valueReference="100028" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="p[30]" valueReference="100029" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="p[31]" valueReference="100030" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="p[32]" valueReference="100031" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="p[33]" valueReference="100032" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="p[34]" valueReference="100033" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="p[35]" valueReference="100034" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="p[36]" valueReference="100035" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="p[37]" valueReference="100036" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="p[38]" valueReference="100037" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="p[39]" valueReference="100038" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="p[40]" valueReference="100039" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="p[41]" valueReference="100040" description="absolute fluid pressure at the wetted node (load at the end of the step)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="vn[1]" valueReference="200000" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="vn[2]" valueReference="200001" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="vn[3]" valueReference="200002" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="vn[4]" valueReference="200003" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="vn[5]" valueReference="200004" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="vn[6]" valueReference="200005" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="vn[7]" valueReference="200006" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="vn[8]" valueReference="200007" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="vn[9]" valueReference="200008" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="vn[10]" valueReference="200009" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="vn[11]" valueReference="200010" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="vn[12]" valueReference="200011" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="vn[13]" valueReference="200012" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="vn[14]" valueReference="200013" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="vn[15]" valueReference="200014" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="vn[16]" valueReference="200015" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="vn[17]" valueReference="200016" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="vn[18]" valueReference="200017" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="vn[19]" valueReference="200018" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="vn[20]" valueReference="200019" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="vn[21]" valueReference="200020" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="vn[22]" valueReference="200021" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="vn[23]" valueReference="200022" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="vn[24]" valueReference="200023" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="vn[25]" valueReference="200024" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="vn[26]" valueReference="200025" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="vn[27]" valueReference="200026" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="vn[28]" valueReference="200027" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="vn[29]" valueReference="200028" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="vn[30]" valueReference="200029" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="vn[31]" valueReference="200030" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="vn[32]" valueReference="200031" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="vn[33]" valueReference="200032" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="vn[34]" valueReference="200033" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="vn[35]" valueReference="200034" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="vn[36]" valueReference="200035" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="vn[37]" valueReference="200036" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="vn[38]" valueReference="200037" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="vn[39]" valueReference="200038" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="vn[40]" valueReference="200039" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="vn[41]" valueReference="200040" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="un[1]" valueReference="300000" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="un[2]" valueReference="300001" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="un[3]" valueReference="300002" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="un[4]" valueReference="300003" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="un[5]" valueReference="300004" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="un[6]" valueReference="300005" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="un[7]" valueReference="300006" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="un[8]" valueReference="300007" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="un[9]" valueReference="300008" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="un[10]" valueReference="300009" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="un[11]" valueReference="300010" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="un[12]" valueReference="300011" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="un[13]" valueReference="300012" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="un[14]" valueReference="300013" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="un[15]" valueReference="300014" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="un[16]" valueReference="300015" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="un[17]" valueReference="300016" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="un[18]" valueReference="300017" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="un[19]" valueReference="300018" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="un[20]" valueReference="300019" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="un[21]" valueReference="300020" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="un[22]" valueReference="300021" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="un[23]" valueReference="300022" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="un[24]" valueReference="300023" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="un[25]" valueReference="300024" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="un[26]" valueReference="300025" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="un[27]" valueReference="300026" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="un[28]" valueReference="300027" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="un[29]" valueReference="300028" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="un[30]" valueReference="300029" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="un[31]" valueReference="300030" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="un[32]" valueReference="300031" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="un[33]" valueReference="300032" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="un[34]" valueReference="300033" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="un[35]" valueReference="300034" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="un[36]" valueReference="300035" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="un[37]" valueReference="300036" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="un[38]" valueReference="300037" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="un[39]" valueReference="300038" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="un[40]" valueReference="300039" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="un[41]" valueReference="300040" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="vn_north" valueReference="1000" description="normal velocity of interface node 1 (axis / north pole), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="un_north" valueReference="1001" description="normal displacement of interface node 1, preload included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="vn_south" valueReference="1002" description="normal velocity of the last interface node (south pole / wall edge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="un_south" valueReference="1003" description="normal displacement of the last interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="strain_energy" valueReference="1004" description="strain energy of the whole body (2 pi x per radian)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="kinetic_energy" valueReference="1005" description="kinetic energy of the whole body" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="dt_next" valueReference="1006" description="always 0: the implicit Newmark integrator has no step preference" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="un_preload_north" valueReference="1007" description="static preload displacement of node 1 under p_inf" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="r_if[1]" valueReference="400000" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="r_if[2]" valueReference="400001" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="r_if[3]" valueReference="400002" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="r_if[4]" valueReference="400003" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="r_if[5]" valueReference="400004" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="r_if[6]" valueReference="400005" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="r_if[7]" valueReference="400006" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="r_if[8]" valueReference="400007" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="r_if[9]" valueReference="400008" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="r_if[10]" valueReference="400009" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="r_if[11]" valueReference="400010" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="r_if[12]" valueReference="400011" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="r_if[13]" valueReference="400012" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="r_if[14]" valueReference="400013" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="r_if[15]" valueReference="400014" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="r_if[16]" valueReference="400015" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="r_if[17]" valueReference="400016" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="r_if[18]" valueReference="400017" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="r_if[19]" valueReference="400018" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="r_if[20]" valueReference="400019" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="r_if[21]" valueReference="400020" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="r_if[22]" valueReference="400021" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="r_if[23]" valueReference="400022" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="r_if[24]" valueReference="400023" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="r_if[25]" valueReference="400024" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="r_if[26]" valueReference="400025" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="r_if[27]" valueReference="400026" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="r_if[28]" valueReference="400027" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="r_if[29]" valueReference="400028" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="r_if[30]" valueReference="400029" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="r_if[31]" valueReference="400030" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="r_if[32]" valueReference="400031" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="r_if[33]" valueReference="400032" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="r_if[34]" valueReference="400033" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="r_if[35]" valueReference="400034" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="r_if[36]" valueReference="400035" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="r_if[37]" valueReference="400036" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="r_if[38]" valueReference="400037" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="r_if[39]" valueReference="400038" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="r_if[40]" valueReference="400039" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="r_if[41]" valueReference="400040" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="z_if[1]" valueReference="500000" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="z_if[2]" valueReference="500001" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="z_if[3]" valueReference="500002" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="z_if[4]" valueReference="500003" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="z_if[5]" valueReference="500004" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="z_if[6]" valueReference="500005" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="z_if[7]" valueReference="500006" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="z_if[8]" valueReference="500007" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="z_if[9]" valueReference="500008" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="z_if[10]" valueReference="500009" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="z_if[11]" valueReference="500010" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="z_if[12]" valueReference="500011" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="z_if[13]" valueReference="500012" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="z_if[14]" valueReference="500013" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="z_if[15]" valueReference="500014" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="z_if[16]" valueReference="500015" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="z_if[17]" valueReference="500016" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="z_if[18]" valueReference="500017" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="z_if[19]" valueReference="500018" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="z_if[20]" valueReference="500019" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="z_if[21]" valueReference="500020" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="z_if[22]" valueReference="500021" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="z_if[23]" valueReference="500022" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="z_if[24]" valueReference="500023" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="z_if[25]" valueReference="500024" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="z_if[26]" valueReference="500025" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="z_if[27]" valueReference="500026" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="z_if[28]" valueReference="500027" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="z_if[29]" valueReference="500028" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="z_if[30]" valueReference="500029" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="z_if[31]" valueReference="500030" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="z_if[32]" valueReference="500031" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="z_if[33]" valueReference="500032" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="z_if[34]" valueReference="500033" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="z_if[35]" valueReference="500034" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="z_if[36]" valueReference="500035" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="z_if[37]" valueReference="500036" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="z_if[38]" valueReference="500037" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="z_if[39]" valueReference="500038" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="z_if[40]" valueReference="500039" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="z_if[41]" valueReference="500040" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="m_if[1]" valueReference="600000" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="m_if[2]" valueReference="600001" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="m_if[3]" valueReference="600002" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="m_if[4]" valueReference="600003" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="m_if[5]" valueReference="600004" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="m_if[6]" valueReference="600005" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="m_if[7]" valueReference="600006" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="m_if[8]" valueReference="600007" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="m_if[9]" valueReference="600008" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="m_if[10]" valueReference="600009" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="m_if[11]" valueReference="600010" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="m_if[12]" valueReference="600011" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="m_if[13]" valueReference="600012" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="m_if[14]" valueReference="600013" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="m_if[15]" valueReference="600014" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="m_if[16]" valueReference="600015" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="m_if[17]" valueReference="600016" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="m_if[18]" valueReference="600017" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="m_if[19]" valueReference="600018" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="m_if[20]" valueReference="600019" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="m_if[21]" valueReference="600020" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="m_if[22]" valueReference="600021" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="m_if[23]" valueReference="600022" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="m_if[24]" valueReference="600023" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="m_if[25]" valueReference="600024" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="m_if[26]" valueReference="600025" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="m_if[27]" valueReference="600026" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="m_if[28]" valueReference="600027" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="m_if[29]" valueReference="600028" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="m_if[30]" valueReference="600029" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="m_if[31]" valueReference="600030" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="m_if[32]" valueReference="600031" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="m_if[33]" valueReference="600032" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="m_if[34]" valueReference="600033" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="m_if[35]" valueReference="600034" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="m_if[36]" valueReference="600035" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="m_if[37]" valueReference="600036" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="m_if[38]" valueReference="600037" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="m_if[39]" valueReference="600038" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="m_if[40]" valueReference="600039" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="m_if[41]" valueReference="600040" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="von_mises[1]" valueReference="700000" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="von_mises[2]" valueReference="700001" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="von_mises[3]" valueReference="700002" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="von_mises[4]" valueReference="700003" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="von_mises[5]" valueReference="700004" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="von_mises[6]" valueReference="700005" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="von_mises[7]" valueReference="700006" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="von_mises[8]" valueReference="700007" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="von_mises[9]" valueReference="700008" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="von_mises[10]" valueReference="700009" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="von_mises[11]" valueReference="700010" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="von_mises[12]" valueReference="700011" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="von_mises[13]" valueReference="700012" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="von_mises[14]" valueReference="700013" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="von_mises[15]" valueReference="700014" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="von_mises[16]" valueReference="700015" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="von_mises[17]" valueReference="700016" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="von_mises[18]" valueReference="700017" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="von_mises[19]" valueReference="700018" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="von_mises[20]" valueReference="700019" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="von_mises[21]" valueReference="700020" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="von_mises[22]" valueReference="700021" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="von_mises[23]" valueReference="700022" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="von_mises[24]" valueReference="700023" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="von_mises[25]" valueReference="700024" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="von_mises[26]" valueReference="700025" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="von_mises[27]" valueReference="700026" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="von_mises[28]" valueReference="700027" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="von_mises[29]" valueReference="700028" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="von_mises[30]" valueReference="700029" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="von_mises[31]" valueReference="700030" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="von_mises[32]" valueReference="700031" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="von_mises[33]" valueReference="700032" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="von_mises[34]" valueReference="700033" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="von_mises[35]" valueReference="700034" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="von_mises[36]" valueReference="700035" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="von_mises[37]" valueReference="700036" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="von_mises[38]" valueReference="700037" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="von_mises[39]" valueReference="700038" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="von_mises[40]" valueReference="700039" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="von_mises[41]" valueReference="700040" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="von_mises[42]" valueReference="700041" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="von_mises[43]" valueReference="700042" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="von_mises[44]" valueReference="700043" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="von_mises[45]" valueReference="700044" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="von_mises[46]" valueReference="700045" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="von_mises[47]" valueReference="700046" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="von_mises[48]" valueReference="700047" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="von_mises[49]" valueReference="700048" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="von_mises[50]" valueReference="700049" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="von_mises[51]" valueReference="700050" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="von_mises[52]" valueReference="700051" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="von_mises[53]" valueReference="700052" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="von_mises[54]" valueReference="700053" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="von_mises[55]" valueReference="700054" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="von_mises[56]" valueReference="700055" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="von_mises[57]" valueReference="700056" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="von_mises[58]" valueReference="700057" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="von_mises[59]" valueReference="700058" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="von_mises[60]" valueReference="700059" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="von_mises[61]" valueReference="700060" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="von_mises[62]" valueReference="700061" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="von_mises[63]" valueReference="700062" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="von_mises[64]" valueReference="700063" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="von_mises[65]" valueReference="700064" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="von_mises[66]" valueReference="700065" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="von_mises[67]" valueReference="700066" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="von_mises[68]" valueReference="700067" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="von_mises[69]" valueReference="700068" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="von_mises[70]" valueReference="700069" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="von_mises[71]" valueReference="700070" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="von_mises[72]" valueReference="700071" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="von_mises[73]" valueReference="700072" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="von_mises[74]" valueReference="700073" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="von_mises[75]" valueReference="700074" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="von_mises[76]" valueReference="700075" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="von_mises[77]" valueReference="700076" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="von_mises[78]" valueReference="700077" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="von_mises[79]" valueReference="700078" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="von_mises[80]" valueReference="700079" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="von_mises[81]" valueReference="700080" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="von_mises[82]" valueReference="700081" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="von_mises[83]" valueReference="700082" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="von_mises[84]" valueReference="700083" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="von_mises[85]" valueReference="700084" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="von_mises[86]" valueReference="700085" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="von_mises[87]" valueReference="700086" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="von_mises[88]" valueReference="700087" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="von_mises[89]" valueReference="700088" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="von_mises[90]" valueReference="700089" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="von_mises[91]" valueReference="700090" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="von_mises[92]" valueReference="700091" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="von_mises[93]" valueReference="700092" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="von_mises[94]" valueReference="700093" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="von_mises[95]" valueReference="700094" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="von_mises[96]" valueReference="700095" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="von_mises[97]" valueReference="700096" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="von_mises[98]" valueReference="700097" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="von_mises[99]" valueReference="700098" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="von_mises[100]" valueReference="700099" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="von_mises[101]" valueReference="700100" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="von_mises[102]" valueReference="700101" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="von_mises[103]" valueReference="700102" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="von_mises[104]" valueReference="700103" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="von_mises[105]" valueReference="700104" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="von_mises[106]" valueReference="700105" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="von_mises[107]" valueReference="700106" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="von_mises[108]" valueReference="700107" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="von_mises[109]" valueReference="700108" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="von_mises[110]" valueReference="700109" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="von_mises[111]" valueReference="700110" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="von_mises[112]" valueReference="700111" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="von_mises[113]" valueReference="700112" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="von_mises[114]" valueReference="700113" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="von_mises[115]" valueReference="700114" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="von_mises[116]" valueReference="700115" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="von_mises[117]" valueReference="700116" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="von_mises[118]" valueReference="700117" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="von_mises[119]" valueReference="700118" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="von_mises[120]" valueReference="700119" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="von_mises[121]" valueReference="700120" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="von_mises[122]" valueReference="700121" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="von_mises[123]" valueReference="700122" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="von_mises[124]" valueReference="700123" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="von_mises[125]" valueReference="700124" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="von_mises[126]" valueReference="700125" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="von_mises[127]" valueReference="700126" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="von_mises[128]" valueReference="700127" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="von_mises[129]" valueReference="700128" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="von_mises[130]" valueReference="700129" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="von_mises[131]" valueReference="700130" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="von_mises[132]" valueReference="700131" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="von_mises[133]" valueReference="700132" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="von_mises[134]" valueReference="700133" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="von_mises[135]" valueReference="700134" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="von_mises[136]" valueReference="700135" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="von_mises[137]" valueReference="700136" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="von_mises[138]" valueReference="700137" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="von_mises[139]" valueReference="700138" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="von_mises[140]" valueReference="700139" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="von_mises[141]" valueReference="700140" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="von_mises[142]" valueReference="700141" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="von_mises[143]" valueReference="700142" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="von_mises[144]" valueReference="700143" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="von_mises[145]" valueReference="700144" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="von_mises[146]" valueReference="700145" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="von_mises[147]" valueReference="700146" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="von_mises[148]" valueReference="700147" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="von_mises[149]" valueReference="700148" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="von_mises[150]" valueReference="700149" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="von_mises[151]" valueReference="700150" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="von_mises[152]" valueReference="700151" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="von_mises[153]" valueReference="700152" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="von_mises[154]" valueReference="700153" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="von_mises[155]" valueReference="700154" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="von_mises[156]" valueReference="700155" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="von_mises[157]" valueReference="700156" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="von_mises[158]" valueReference="700157" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="von_mises[159]" valueReference="700158" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="von_mises[160]" valueReference="700159" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="von_mises[161]" valueReference="700160" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="von_mises[162]" valueReference="700161" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="von_mises[163]" valueReference="700162" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="von_mises[164]" valueReference="700163" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="von_mises[165]" valueReference="700164" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="von_mises[166]" valueReference="700165" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="von_mises[167]" valueReference="700166" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="von_mises[168]" valueReference="700167" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="von_mises[169]" valueReference="700168" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="von_mises[170]" valueReference="700169" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="von_mises[171]" valueReference="700170" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="von_mises[172]" valueReference="700171" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="von_mises[173]" valueReference="700172" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="von_mises[174]" valueReference="700173" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="von_mises[175]" valueReference="700174" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="von_mises[176]" valueReference="700175" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="von_mises[177]" valueReference="700176" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="von_mises[178]" valueReference="700177" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="von_mises[179]" valueReference="700178" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="von_mises[180]" valueReference="700179" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="von_mises[181]" valueReference="700180" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="von_mises[182]" valueReference="700181" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="von_mises[183]" valueReference="700182" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="von_mises[184]" valueReference="700183" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="von_mises[185]" valueReference="700184" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="von_mises[186]" valueReference="700185" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="von_mises[187]" valueReference="700186" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="von_mises[188]" valueReference="700187" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="von_mises[189]" valueReference="700188" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="von_mises[190]" valueReference="700189" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="von_mises[191]" valueReference="700190" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="von_mises[192]" valueReference="700191" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="von_mises[193]" valueReference="700192" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="von_mises[194]" valueReference="700193" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="von_mises[195]" valueReference="700194" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="von_mises[196]" valueReference="700195" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="von_mises[197]" valueReference="700196" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="von_mises[198]" valueReference="700197" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="von_mises[199]" valueReference="700198" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="von_mises[200]" valueReference="700199" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="von_mises[201]" valueReference="700200" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="von_mises[202]" valueReference="700201" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="von_mises[203]" valueReference="700202" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="von_mises[204]" valueReference="700203" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="von_mises[205]" valueReference="700204" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="von_mises[206]" valueReference="700205" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="von_mises[207]" valueReference="700206" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="von_mises[208]" valueReference="700207" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="von_mises[209]" valueReference="700208" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="von_mises[210]" valueReference="700209" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="von_mises[211]" valueReference="700210" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="von_mises[212]" valueReference="700211" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="von_mises[213]" valueReference="700212" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="von_mises[214]" valueReference="700213" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="von_mises[215]" valueReference="700214" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="von_mises[216]" valueReference="700215" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="von_mises[217]" valueReference="700216" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="von_mises[218]" valueReference="700217" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="von_mises[219]" valueReference="700218" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="von_mises[220]" valueReference="700219" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="von_mises[221]" valueReference="700220" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="von_mises[222]" valueReference="700221" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="von_mises[223]" valueReference="700222" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="von_mises[224]" valueReference="700223" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="von_mises[225]" valueReference="700224" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="von_mises[226]" valueReference="700225" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="von_mises[227]" valueReference="700226" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="von_mises[228]" valueReference="700227" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="von_mises[229]" valueReference="700228" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="von_mises[230]" valueReference="700229" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="von_mises[231]" valueReference="700230" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="von_mises[232]" valueReference="700231" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="von_mises[233]" valueReference="700232" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="von_mises[234]" valueReference="700233" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="von_mises[235]" valueReference="700234" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="von_mises[236]" valueReference="700235" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="von_mises[237]" valueReference="700236" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="von_mises[238]" valueReference="700237" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="von_mises[239]" valueReference="700238" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="von_mises[240]" valueReference="700239" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="von_mises[241]" valueReference="700240" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="von_mises[242]" valueReference="700241" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="von_mises[243]" valueReference="700242" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="von_mises[244]" valueReference="700243" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="von_mises[245]" valueReference="700244" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="von_mises[246]" valueReference="700245" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="von_mises[247]" valueReference="700246" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="von_mises[248]" valueReference="700247" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="von_mises[249]" valueReference="700248" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="von_mises[250]" valueReference="700249" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="von_mises[251]" valueReference="700250" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="von_mises[252]" valueReference="700251" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="von_mises[253]" valueReference="700252" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="von_mises[254]" valueReference="700253" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="von_mises[255]" valueReference="700254" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="von_mises[256]" valueReference="700255" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="von_mises[257]" valueReference="700256" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="von_mises[258]" valueReference="700257" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="von_mises[259]" valueReference="700258" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="von_mises[260]" valueReference="700259" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="von_mises[261]" valueReference="700260" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="von_mises[262]" valueReference="700261" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="von_mises[263]" valueReference="700262" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="von_mises[264]" valueReference="700263" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="von_mises[265]" valueReference="700264" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="von_mises[266]" valueReference="700265" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="von_mises[267]" valueReference="700266" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="von_mises[268]" valueReference="700267" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="von_mises[269]" valueReference="700268" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="von_mises[270]" valueReference="700269" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="von_mises[271]" valueReference="700270" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="von_mises[272]" valueReference="700271" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="von_mises[273]" valueReference="700272" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="von_mises[274]" valueReference="700273" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="von_mises[275]" valueReference="700274" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="von_mises[276]" valueReference="700275" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="von_mises[277]" valueReference="700276" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="von_mises[278]" valueReference="700277" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="von_mises[279]" valueReference="700278" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="von_mises[280]" valueReference="700279" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="von_mises[281]" valueReference="700280" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="von_mises[282]" valueReference="700281" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="von_mises[283]" valueReference="700282" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="von_mises[284]" valueReference="700283" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="von_mises[285]" valueReference="700284" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="von_mises[286]" valueReference="700285" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="von_mises[287]" valueReference="700286" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="von_mises[288]" valueReference="700287" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="von_mises[289]" valueReference="700288" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="von_mises[290]" valueReference="700289" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="von_mises[291]" valueReference="700290" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="von_mises[292]" valueReference="700291" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="von_mises[293]" valueReference="700292" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="von_mises[294]" valueReference="700293" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="von_mises[295]" valueReference="700294" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="von_mises[296]" valueReference="700295" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="von_mises[297]" valueReference="700296" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="von_mises[298]" valueReference="700297" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="von_mises[299]" valueReference="700298" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="von_mises[300]" valueReference="700299" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="von_mises[301]" valueReference="700300" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="von_mises[302]" valueReference="700301" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="von_mises[303]" valueReference="700302" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="von_mises[304]" valueReference="700303" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="von_mises[305]" valueReference="700304" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="von_mises[306]" valueReference="700305" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="von_mises[307]" valueReference="700306" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="von_mises[308]" valueReference="700307" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="von_mises[309]" valueReference="700308" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="von_mises[310]" valueReference="700309" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="von_mises[311]" valueReference="700310" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="von_mises[312]" valueReference="700311" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="von_mises[313]" valueReference="700312" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="von_mises[314]" valueReference="700313" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="von_mises[315]" valueReference="700314" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="von_mises[316]" valueReference="700315" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="von_mises[317]" valueReference="700316" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="von_mises[318]" valueReference="700317" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="von_mises[319]" valueReference="700318" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="von_mises[320]" valueReference="700319" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="von_mises[321]" valueReference="700320" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="von_mises[322]" valueReference="700321" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="von_mises[323]" valueReference="700322" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="von_mises[324]" valueReference="700323" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="von_mises[325]" valueReference="700324" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="von_mises[326]" valueReference="700325" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="von_mises[327]" valueReference="700326" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="von_mises[328]" valueReference="700327" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="von_mises[329]" valueReference="700328" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="von_mises[330]" valueReference="700329" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="von_mises[331]" valueReference="700330" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="von_mises[332]" valueReference="700331" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="von_mises[333]" valueReference="700332" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="von_mises[334]" valueReference="700333" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="von_mises[335]" valueReference="700334" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="von_mises[336]" valueReference="700335" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="von_mises[337]" valueReference="700336" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="von_mises[338]" valueReference="700337" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="von_mises[339]" valueReference="700338" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="von_mises[340]" valueReference="700339" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="von_mises[341]" valueReference="700340" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="von_mises[342]" valueReference="700341" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="von_mises[343]" valueReference="700342" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="von_mises[344]" valueReference="700343" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="von_mises[345]" valueReference="700344" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="von_mises[346]" valueReference="700345" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="von_mises[347]" valueReference="700346" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="von_mises[348]" valueReference="700347" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="von_mises[349]" valueReference="700348" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="von_mises[350]" valueReference="700349" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="von_mises[351]" valueReference="700350" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="von_mises[352]" valueReference="700351" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="von_mises[353]" valueReference="700352" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="von_mises[354]" valueReference="700353" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="von_mises[355]" valueReference="700354" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="von_mises[356]" valueReference="700355" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="von_mises[357]" valueReference="700356" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="von_mises[358]" valueReference="700357" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="von_mises[359]" valueReference="700358" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="von_mises[360]" valueReference="700359" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="von_mises[361]" valueReference="700360" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="von_mises[362]" valueReference="700361" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="von_mises[363]" valueReference="700362" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="von_mises[364]" valueReference="700363" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="von_mises[365]" valueReference="700364" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="von_mises[366]" valueReference="700365" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="von_mises[367]" valueReference="700366" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="von_mises[368]" valueReference="700367" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="von_mises[369]" valueReference="700368" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="von_mises[370]" valueReference="700369" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="von_mises[371]" valueReference="700370" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="von_mises[372]" valueReference="700371" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="von_mises[373]" valueReference="700372" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="von_mises[374]" valueReference="700373" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="von_mises[375]" valueReference="700374" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="von_mises[376]" valueReference="700375" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="von_mises[377]" valueReference="700376" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="von_mises[378]" valueReference="700377" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="von_mises[379]" valueReference="700378" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="von_mises[380]" valueReference="700379" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="von_mises[381]" valueReference="700380" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="von_mises[382]" valueReference="700381" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="von_mises[383]" valueReference="700382" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="von_mises[384]" valueReference="700383" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="von_mises[385]" valueReference="700384" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="von_mises[386]" valueReference="700385" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="von_mises[387]" valueReference="700386" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="von_mises[388]" valueReference="700387" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="von_mises[389]" valueReference="700388" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="von_mises[390]" valueReference="700389" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="von_mises[391]" valueReference="700390" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="von_mises[392]" valueReference="700391" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="von_mises[393]" valueReference="700392" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="von_mises[394]" valueReference="700393" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="von_mises[395]" valueReference="700394" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="von_mises[396]" valueReference="700395" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="von_mises[397]" valueReference="700396" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="von_mises[398]" valueReference="700397" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="von_mises[399]" valueReference="700398" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="von_mises[400]" valueReference="700399" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="von_mises[401]" valueReference="700400" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="von_mises[402]" valueReference="700401" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="von_mises[403]" valueReference="700402" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="von_mises[404]" valueReference="700403" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="von_mises[405]" valueReference="700404" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="von_mises[406]" valueReference="700405" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="von_mises[407]" valueReference="700406" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="von_mises[408]" valueReference="700407" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="von_mises[409]" valueReference="700408" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="von_mises[410]" valueReference="700409" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="von_mises[411]" valueReference="700410" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="von_mises[412]" valueReference="700411" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="von_mises[413]" valueReference="700412" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="von_mises[414]" valueReference="700413" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="von_mises[415]" valueReference="700414" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="von_mises[416]" valueReference="700415" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="von_mises[417]" valueReference="700416" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="von_mises[418]" valueReference="700417" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="von_mises[419]" valueReference="700418" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="von_mises[420]" valueReference="700419" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="von_mises[421]" valueReference="700420" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="von_mises[422]" valueReference="700421" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="von_mises[423]" valueReference="700422" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="von_mises[424]" valueReference="700423" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="von_mises[425]" valueReference="700424" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="von_mises[426]" valueReference="700425" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="von_mises[427]" valueReference="700426" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="von_mises[428]" valueReference="700427" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="von_mises[429]" valueReference="700428" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="von_mises[430]" valueReference="700429" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="von_mises[431]" valueReference="700430" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="von_mises[432]" valueReference="700431" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="von_mises[433]" valueReference="700432" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="von_mises[434]" valueReference="700433" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="von_mises[435]" valueReference="700434" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="von_mises[436]" valueReference="700435" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="von_mises[437]" valueReference="700436" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="von_mises[438]" valueReference="700437" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="von_mises[439]" valueReference="700438" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="von_mises[440]" valueReference="700439" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="von_mises[441]" valueReference="700440" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="von_mises[442]" valueReference="700441" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="von_mises[443]" valueReference="700442" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="von_mises[444]" valueReference="700443" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="von_mises[445]" valueReference="700444" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="von_mises[446]" valueReference="700445" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="von_mises[447]" valueReference="700446" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="von_mises[448]" valueReference="700447" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="von_mises[449]" valueReference="700448" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="von_mises[450]" valueReference="700449" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="von_mises[451]" valueReference="700450" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="von_mises[452]" valueReference="700451" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="von_mises[453]" valueReference="700452" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="von_mises[454]" valueReference="700453" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="von_mises[455]" valueReference="700454" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="von_mises[456]" valueReference="700455" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="von_mises[457]" valueReference="700456" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="von_mises[458]" valueReference="700457" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="von_mises[459]" valueReference="700458" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="von_mises[460]" valueReference="700459" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="von_mises[461]" valueReference="700460" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="von_mises[462]" valueReference="700461" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="von_mises[463]" valueReference="700462" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="von_mises[464]" valueReference="700463" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="von_mises[465]" valueReference="700464" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="von_mises[466]" valueReference="700465" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="von_mises[467]" valueReference="700466" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="von_mises[468]" valueReference="700467" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="von_mises[469]" valueReference="700468" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="von_mises[470]" valueReference="700469" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="von_mises[471]" valueReference="700470" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="von_mises[472]" valueReference="700471" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="von_mises[473]" valueReference="700472" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="von_mises[474]" valueReference="700473" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="von_mises[475]" valueReference="700474" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="von_mises[476]" valueReference="700475" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="von_mises[477]" valueReference="700476" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="von_mises[478]" valueReference="700477" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="von_mises[479]" valueReference="700478" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="von_mises[480]" valueReference="700479" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="u_r[1]" valueReference="800000" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="u_r[2]" valueReference="800001" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="u_r[3]" valueReference="800002" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="u_r[4]" valueReference="800003" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="u_r[5]" valueReference="800004" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="u_r[6]" valueReference="800005" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="u_r[7]" valueReference="800006" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="u_r[8]" valueReference="800007" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="u_r[9]" valueReference="800008" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="u_r[10]" valueReference="800009" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="u_r[11]" valueReference="800010" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="u_r[12]" valueReference="800011" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="u_r[13]" valueReference="800012" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="u_r[14]" valueReference="800013" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="u_r[15]" valueReference="800014" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="u_r[16]" valueReference="800015" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="u_r[17]" valueReference="800016" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="u_r[18]" valueReference="800017" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="u_r[19]" valueReference="800018" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="u_r[20]" valueReference="800019" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="u_r[21]" valueReference="800020" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="u_r[22]" valueReference="800021" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="u_r[23]" valueReference="800022" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="u_r[24]" valueReference="800023" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="u_r[25]" valueReference="800024" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="u_r[26]" valueReference="800025" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="u_r[27]" valueReference="800026" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="u_r[28]" valueReference="800027" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="u_r[29]" valueReference="800028" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="u_r[30]" valueReference="800029" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="u_r[31]" valueReference="800030" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="u_r[32]" valueReference="800031" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="u_r[33]" valueReference="800032" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="u_r[34]" valueReference="800033" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="u_r[35]" valueReference="800034" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="u_r[36]" valueReference="800035" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="u_r[37]" valueReference="800036" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="u_r[38]" valueReference="800037" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="u_r[39]" valueReference="800038" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="u_r[40]" valueReference="800039" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="u_r[41]" valueReference="800040" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="u_r[42]" valueReference="800041" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="u_r[43]" valueReference="800042" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="u_r[44]" valueReference="800043" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="u_r[45]" valueReference="800044" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="u_r[46]" valueReference="800045" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="u_r[47]" valueReference="800046" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="u_r[48]" valueReference="800047" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="u_r[49]" valueReference="800048" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="u_r[50]" valueReference="800049" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="u_r[51]" valueReference="800050" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="u_r[52]" valueReference="800051" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="u_r[53]" valueReference="800052" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="u_r[54]" valueReference="800053" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="u_r[55]" valueReference="800054" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="u_r[56]" valueReference="800055" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="u_r[57]" valueReference="800056" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="u_r[58]" valueReference="800057" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="u_r[59]" valueReference="800058" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="u_r[60]" valueReference="800059" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="u_r[61]" valueReference="800060" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="u_r[62]" valueReference="800061" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="u_r[63]" valueReference="800062" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="u_r[64]" valueReference="800063" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="u_r[65]" valueReference="800064" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="u_r[66]" valueReference="800065" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="u_r[67]" valueReference="800066" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="u_r[68]" valueReference="800067" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="u_r[69]" valueReference="800068" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="u_r[70]" valueReference="800069" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="u_r[71]" valueReference="800070" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="u_r[72]" valueReference="800071" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="u_r[73]" valueReference="800072" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="u_r[74]" valueReference="800073" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="u_r[75]" valueReference="800074" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="u_r[76]" valueReference="800075" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="u_r[77]" valueReference="800076" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="u_r[78]" valueReference="800077" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="u_r[79]" valueReference="800078" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="u_r[80]" valueReference="800079" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="u_r[81]" valueReference="800080" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="u_r[82]" valueReference="800081" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="u_r[83]" valueReference="800082" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="u_r[84]" valueReference="800083" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="u_r[85]" valueReference="800084" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="u_r[86]" valueReference="800085" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="u_r[87]" valueReference="800086" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="u_r[88]" valueReference="800087" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="u_r[89]" valueReference="800088" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="u_r[90]" valueReference="800089" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="u_r[91]" valueReference="800090" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="u_r[92]" valueReference="800091" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="u_r[93]" valueReference="800092" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="u_r[94]" valueReference="800093" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="u_r[95]" valueReference="800094" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="u_r[96]" valueReference="800095" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="u_r[97]" valueReference="800096" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="u_r[98]" valueReference="800097" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="u_r[99]" valueReference="800098" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="u_r[100]" valueReference="800099" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="u_r[101]" valueReference="800100" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="u_r[102]" valueReference="800101" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="u_r[103]" valueReference="800102" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="u_r[104]" valueReference="800103" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="u_r[105]" valueReference="800104" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="u_r[106]" valueReference="800105" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="u_r[107]" valueReference="800106" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="u_r[108]" valueReference="800107" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="u_r[109]" valueReference="800108" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="u_r[110]" valueReference="800109" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="u_r[111]" valueReference="800110" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="u_r[112]" valueReference="800111" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="u_r[113]" valueReference="800112" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="u_r[114]" valueReference="800113" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="u_r[115]" valueReference="800114" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="u_r[116]" valueReference="800115" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="u_r[117]" valueReference="800116" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="u_r[118]" valueReference="800117" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="u_r[119]" valueReference="800118" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="u_r[120]" valueReference="800119" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="u_r[121]" valueReference="800120" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="u_r[122]" valueReference="800121" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="u_r[123]" valueReference="800122" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="u_r[124]" valueReference="800123" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="u_r[125]" valueReference="800124" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="u_r[126]" valueReference="800125" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="u_r[127]" valueReference="800126" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="u_r[128]" valueReference="800127" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="u_r[129]" valueReference="800128" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="u_r[130]" valueReference="800129" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="u_r[131]" valueReference="800130" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="u_r[132]" valueReference="800131" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="u_r[133]" valueReference="800132" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="u_r[134]" valueReference="800133" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="u_r[135]" valueReference="800134" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="u_r[136]" valueReference="800135" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="u_r[137]" valueReference="800136" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="u_r[138]" valueReference="800137" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="u_r[139]" valueReference="800138" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="u_r[140]" valueReference="800139" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="u_r[141]" valueReference="800140" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="u_r[142]" valueReference="800141" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="u_r[143]" valueReference="800142" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="u_r[144]" valueReference="800143" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="u_r[145]" valueReference="800144" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="u_r[146]" valueReference="800145" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="u_r[147]" valueReference="800146" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="u_r[148]" valueReference="800147" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="u_r[149]" valueReference="800148" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="u_r[150]" valueReference="800149" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="u_r[151]" valueReference="800150" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="u_r[152]" valueReference="800151" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="u_r[153]" valueReference="800152" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="u_r[154]" valueReference="800153" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="u_r[155]" valueReference="800154" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="u_r[156]" valueReference="800155" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="u_r[157]" valueReference="800156" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="u_r[158]" valueReference="800157" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="u_r[159]" valueReference="800158" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="u_r[160]" valueReference="800159" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="u_r[161]" valueReference="800160" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="u_r[162]" valueReference="800161" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="u_r[163]" valueReference="800162" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="u_r[164]" valueReference="800163" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="u_r[165]" valueReference="800164" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="u_r[166]" valueReference="800165" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="u_r[167]" valueReference="800166" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="u_r[168]" valueReference="800167" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="u_r[169]" valueReference="800168" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="u_r[170]" valueReference="800169" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="u_r[171]" valueReference="800170" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="u_r[172]" valueReference="800171" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="u_r[173]" valueReference="800172" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="u_r[174]" valueReference="800173" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="u_r[175]" valueReference="800174" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="u_r[176]" valueReference="800175" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="u_r[177]" valueReference="800176" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="u_r[178]" valueReference="800177" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="u_r[179]" valueReference="800178" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="u_r[180]" valueReference="800179" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="u_r[181]" valueReference="800180" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="u_r[182]" valueReference="800181" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="u_r[183]" valueReference="800182" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="u_r[184]" valueReference="800183" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="u_r[185]" valueReference="800184" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="u_r[186]" valueReference="800185" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="u_r[187]" valueReference="800186" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="u_r[188]" valueReference="800187" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="u_r[189]" valueReference="800188" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="u_r[190]" valueReference="800189" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="u_r[191]" valueReference="800190" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="u_r[192]" valueReference="800191" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="u_r[193]" valueReference="800192" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="u_r[194]" valueReference="800193" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="u_r[195]" valueReference="800194" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="u_r[196]" valueReference="800195" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="u_r[197]" valueReference="800196" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="u_r[198]" valueReference="800197" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="u_r[199]" valueReference="800198" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="u_r[200]" valueReference="800199" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="u_r[201]" valueReference="800200" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="u_r[202]" valueReference="800201" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="u_r[203]" valueReference="800202" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="u_r[204]" valueReference="800203" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="u_r[205]" valueReference="800204" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="u_r[206]" valueReference="800205" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="u_r[207]" valueReference="800206" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="u_r[208]" valueReference="800207" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="u_r[209]" valueReference="800208" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="u_r[210]" valueReference="800209" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="u_r[211]" valueReference="800210" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="u_r[212]" valueReference="800211" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="u_r[213]" valueReference="800212" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="u_r[214]" valueReference="800213" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="u_r[215]" valueReference="800214" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="u_r[216]" valueReference="800215" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="u_r[217]" valueReference="800216" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="u_r[218]" valueReference="800217" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="u_r[219]" valueReference="800218" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="u_r[220]" valueReference="800219" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="u_r[221]" valueReference="800220" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="u_r[222]" valueReference="800221" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="u_r[223]" valueReference="800222" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="u_r[224]" valueReference="800223" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="u_r[225]" valueReference="800224" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="u_r[226]" valueReference="800225" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="u_r[227]" valueReference="800226" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="u_r[228]" valueReference="800227" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="u_r[229]" valueReference="800228" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="u_r[230]" valueReference="800229" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="u_r[231]" valueReference="800230" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="u_r[232]" valueReference="800231" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="u_r[233]" valueReference="800232" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="u_r[234]" valueReference="800233" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="u_r[235]" valueReference="800234" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="u_r[236]" valueReference="800235" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="u_r[237]" valueReference="800236" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="u_r[238]" valueReference="800237" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="u_r[239]" valueReference="800238" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="u_r[240]" valueReference="800239" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="u_r[241]" valueReference="800240" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="u_r[242]" valueReference="800241" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="u_r[243]" valueReference="800242" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="u_r[244]" valueReference="800243" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="u_r[245]" valueReference="800244" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="u_r[246]" valueReference="800245" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="u_r[247]" valueReference="800246" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="u_r[248]" valueReference="800247" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="u_r[249]" valueReference="800248" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="u_r[250]" valueReference="800249" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="u_r[251]" valueReference="800250" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="u_r[252]" valueReference="800251" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="u_r[253]" valueReference="800252" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="u_r[254]" valueReference="800253" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="u_r[255]" valueReference="800254" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="u_r[256]" valueReference="800255" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="u_r[257]" valueReference="800256" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="u_r[258]" valueReference="800257" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="u_r[259]" valueReference="800258" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="u_r[260]" valueReference="800259" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="u_r[261]" valueReference="800260" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="u_r[262]" valueReference="800261" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="u_r[263]" valueReference="800262" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="u_r[264]" valueReference="800263" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="u_r[265]" valueReference="800264" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="u_r[266]" valueReference="800265" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="u_r[267]" valueReference="800266" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="u_r[268]" valueReference="800267" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="u_r[269]" valueReference="800268" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="u_r[270]" valueReference="800269" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="u_r[271]" valueReference="800270" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="u_r[272]" valueReference="800271" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="u_r[273]" valueReference="800272" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="u_r[274]" valueReference="800273" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="u_r[275]" valueReference="800274" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="u_r[276]" valueReference="800275" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="u_r[277]" valueReference="800276" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="u_r[278]" valueReference="800277" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="u_r[279]" valueReference="800278" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="u_r[280]" valueReference="800279" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="u_r[281]" valueReference="800280" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="u_r[282]" valueReference="800281" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="u_r[283]" valueReference="800282" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="u_r[284]" valueReference="800283" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="u_r[285]" valueReference="800284" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="u_r[286]" valueReference="800285" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="u_r[287]" valueReference="800286" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="u_r[288]" valueReference="800287" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="u_r[289]" valueReference="800288" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="u_r[290]" valueReference="800289" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="u_r[291]" valueReference="800290" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="u_r[292]" valueReference="800291" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="u_r[293]" valueReference="800292" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="u_r[294]" valueReference="800293" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="u_r[295]" valueReference="800294" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="u_r[296]" valueReference="800295" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="u_r[297]" valueReference="800296" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="u_r[298]" valueReference="800297" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="u_r[299]" valueReference="800298" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="u_r[300]" valueReference="800299" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="u_r[301]" valueReference="800300" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="u_r[302]" valueReference="800301" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="u_r[303]" valueReference="800302" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="u_r[304]" valueReference="800303" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="u_r[305]" valueReference="800304" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="u_r[306]" valueReference="800305" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="u_r[307]" valueReference="800306" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="u_r[308]" valueReference="800307" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="u_r[309]" valueReference="800308" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="u_r[310]" valueReference="800309" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="u_r[311]" valueReference="800310" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="u_r[312]" valueReference="800311" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="u_r[313]" valueReference="800312" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="u_r[314]" valueReference="800313" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="u_r[315]" valueReference="800314" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="u_r[316]" valueReference="800315" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="u_r[317]" valueReference="800316" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="u_r[318]" valueReference="800317" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="u_r[319]" valueReference="800318" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="u_r[320]" valueReference="800319" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="u_r[321]" valueReference="800320" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="u_r[322]" valueReference="800321" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="u_r[323]" valueReference="800322" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="u_r[324]" valueReference="800323" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="u_r[325]" valueReference="800324" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="u_r[326]" valueReference="800325" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="u_r[327]" valueReference="800326" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="u_r[328]" valueReference="800327" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="u_r[329]" valueReference="800328" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="u_r[330]" valueReference="800329" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="u_r[331]" valueReference="800330" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="u_r[332]" valueReference="800331" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="u_r[333]" valueReference="800332" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="u_r[334]" valueReference="800333" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="u_r[335]" valueReference="800334" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="u_r[336]" valueReference="800335" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="u_r[337]" valueReference="800336" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="u_r[338]" valueReference="800337" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="u_r[339]" valueReference="800338" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1082 -->
    <ScalarVariable name="u_r[340]" valueReference="800339" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1083 -->
    <ScalarVariable name="u_r[341]" valueReference="800340" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1084 -->
    <ScalarVariable name="u_r[342]" valueReference="800341" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1085 -->
    <ScalarVariable name="u_r[343]" valueReference="800342" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1086 -->
    <ScalarVariable name="u_r[344]" valueReference="800343" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1087 -->
    <ScalarVariable name="u_r[345]" valueReference="800344" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1088 -->
    <ScalarVariable name="u_r[346]" valueReference="800345" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1089 -->
    <ScalarVariable name="u_r[347]" valueReference="800346" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1090 -->
    <ScalarVariable name="u_r[348]" valueReference="800347" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1091 -->
    <ScalarVariable name="u_r[349]" valueReference="800348" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1092 -->
    <ScalarVariable name="u_r[350]" valueReference="800349" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1093 -->
    <ScalarVariable name="u_r[351]" valueReference="800350" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1094 -->
    <ScalarVariable name="u_r[352]" valueReference="800351" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1095 -->
    <ScalarVariable name="u_r[353]" valueReference="800352" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1096 -->
    <ScalarVariable name="u_r[354]" valueReference="800353" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1097 -->
    <ScalarVariable name="u_r[355]" valueReference="800354" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1098 -->
    <ScalarVariable name="u_r[356]" valueReference="800355" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1099 -->
    <ScalarVariable name="u_r[357]" valueReference="800356" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1100 -->
    <ScalarVariable name="u_r[358]" valueReference="800357" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1101 -->
    <ScalarVariable name="u_r[359]" valueReference="800358" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1102 -->
    <ScalarVariable name="u_r[360]" valueReference="800359" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1103 -->
    <ScalarVariable name="u_r[361]" valueReference="800360" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1104 -->
    <ScalarVariable name="u_r[362]" valueReference="800361" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1105 -->
    <ScalarVariable name="u_r[363]" valueReference="800362" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1106 -->
    <ScalarVariable name="u_r[364]" valueReference="800363" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1107 -->
    <ScalarVariable name="u_r[365]" valueReference="800364" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1108 -->
    <ScalarVariable name="u_r[366]" valueReference="800365" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1109 -->
    <ScalarVariable name="u_r[367]" valueReference="800366" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1110 -->
    <ScalarVariable name="u_r[368]" valueReference="800367" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1111 -->
    <ScalarVariable name="u_r[369]" valueReference="800368" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1112 -->
    <ScalarVariable name="u_r[370]" valueReference="800369" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1113 -->
    <ScalarVariable name="u_r[371]" valueReference="800370" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1114 -->
    <ScalarVariable name="u_r[372]" valueReference="800371" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1115 -->
    <ScalarVariable name="u_r[373]" valueReference="800372" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1116 -->
    <ScalarVariable name="u_r[374]" valueReference="800373" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1117 -->
    <ScalarVariable name="u_r[375]" valueReference="800374" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1118 -->
    <ScalarVariable name="u_r[376]" valueReference="800375" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1119 -->
    <ScalarVariable name="u_r[377]" valueReference="800376" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1120 -->
    <ScalarVariable name="u_r[378]" valueReference="800377" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1121 -->
    <ScalarVariable name="u_r[379]" valueReference="800378" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1122 -->
    <ScalarVariable name="u_r[380]" valueReference="800379" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1123 -->
    <ScalarVariable name="u_r[381]" valueReference="800380" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1124 -->
    <ScalarVariable name="u_r[382]" valueReference="800381" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1125 -->
    <ScalarVariable name="u_r[383]" valueReference="800382" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1126 -->
    <ScalarVariable name="u_r[384]" valueReference="800383" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1127 -->
    <ScalarVariable name="u_r[385]" valueReference="800384" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1128 -->
    <ScalarVariable name="u_r[386]" valueReference="800385" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1129 -->
    <ScalarVariable name="u_r[387]" valueReference="800386" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1130 -->
    <ScalarVariable name="u_r[388]" valueReference="800387" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1131 -->
    <ScalarVariable name="u_r[389]" valueReference="800388" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1132 -->
    <ScalarVariable name="u_r[390]" valueReference="800389" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1133 -->
    <ScalarVariable name="u_r[391]" valueReference="800390" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1134 -->
    <ScalarVariable name="u_r[392]" valueReference="800391" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1135 -->
    <ScalarVariable name="u_r[393]" valueReference="800392" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1136 -->
    <ScalarVariable name="u_r[394]" valueReference="800393" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1137 -->
    <ScalarVariable name="u_r[395]" valueReference="800394" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1138 -->
    <ScalarVariable name="u_r[396]" valueReference="800395" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1139 -->
    <ScalarVariable name="u_r[397]" valueReference="800396" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1140 -->
    <ScalarVariable name="u_r[398]" valueReference="800397" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1141 -->
    <ScalarVariable name="u_r[399]" valueReference="800398" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1142 -->
    <ScalarVariable name="u_r[400]" valueReference="800399" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1143 -->
    <ScalarVariable name="u_r[401]" valueReference="800400" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1144 -->
    <ScalarVariable name="u_r[402]" valueReference="800401" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1145 -->
    <ScalarVariable name="u_r[403]" valueReference="800402" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1146 -->
    <ScalarVariable name="u_r[404]" valueReference="800403" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1147 -->
    <ScalarVariable name="u_r[405]" valueReference="800404" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1148 -->
    <ScalarVariable name="u_r[406]" valueReference="800405" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1149 -->
    <ScalarVariable name="u_r[407]" valueReference="800406" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1150 -->
    <ScalarVariable name="u_r[408]" valueReference="800407" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1151 -->
    <ScalarVariable name="u_r[409]" valueReference="800408" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1152 -->
    <ScalarVariable name="u_r[410]" valueReference="800409" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1153 -->
    <ScalarVariable name="u_r[411]" valueReference="800410" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1154 -->
    <ScalarVariable name="u_r[412]" valueReference="800411" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1155 -->
    <ScalarVariable name="u_r[413]" valueReference="800412" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1156 -->
    <ScalarVariable name="u_r[414]" valueReference="800413" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1157 -->
    <ScalarVariable name="u_r[415]" valueReference="800414" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1158 -->
    <ScalarVariable name="u_r[416]" valueReference="800415" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1159 -->
    <ScalarVariable name="u_r[417]" valueReference="800416" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1160 -->
    <ScalarVariable name="u_r[418]" valueReference="800417" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1161 -->
    <ScalarVariable name="u_r[419]" valueReference="800418" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1162 -->
    <ScalarVariable name="u_r[420]" valueReference="800419" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1163 -->
    <ScalarVariable name="u_r[421]" valueReference="800420" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1164 -->
    <ScalarVariable name="u_r[422]" valueReference="800421" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1165 -->
    <ScalarVariable name="u_r[423]" valueReference="800422" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1166 -->
    <ScalarVariable name="u_r[424]" valueReference="800423" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1167 -->
    <ScalarVariable name="u_r[425]" valueReference="800424" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1168 -->
    <ScalarVariable name="u_r[426]" valueReference="800425" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1169 -->
    <ScalarVariable name="u_r[427]" valueReference="800426" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1170 -->
    <ScalarVariable name="u_r[428]" valueReference="800427" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1171 -->
    <ScalarVariable name="u_r[429]" valueReference="800428" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1172 -->
    <ScalarVariable name="u_r[430]" valueReference="800429" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1173 -->
    <ScalarVariable name="u_r[431]" valueReference="800430" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1174 -->
    <ScalarVariable name="u_r[432]" valueReference="800431" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1175 -->
    <ScalarVariable name="u_r[433]" valueReference="800432" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1176 -->
    <ScalarVariable name="u_r[434]" valueReference="800433" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1177 -->
    <ScalarVariable name="u_r[435]" valueReference="800434" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1178 -->
    <ScalarVariable name="u_r[436]" valueReference="800435" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1179 -->
    <ScalarVariable name="u_r[437]" valueReference="800436" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1180 -->
    <ScalarVariable name="u_r[438]" valueReference="800437" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1181 -->
    <ScalarVariable name="u_r[439]" valueReference="800438" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1182 -->
    <ScalarVariable name="u_r[440]" valueReference="800439" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1183 -->
    <ScalarVariable name="u_r[441]" valueReference="800440" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1184 -->
    <ScalarVariable name="u_r[442]" valueReference="800441" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1185 -->
    <ScalarVariable name="u_r[443]" valueReference="800442" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1186 -->
    <ScalarVariable name="u_r[444]" valueReference="800443" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1187 -->
    <ScalarVariable name="u_r[445]" valueReference="800444" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1188 -->
    <ScalarVariable name="u_r[446]" valueReference="800445" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1189 -->
    <ScalarVariable name="u_r[447]" valueReference="800446" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1190 -->
    <ScalarVariable name="u_r[448]" valueReference="800447" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1191 -->
    <ScalarVariable name="u_r[449]" valueReference="800448" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1192 -->
    <ScalarVariable name="u_r[450]" valueReference="800449" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1193 -->
    <ScalarVariable name="u_r[451]" valueReference="800450" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1194 -->
    <ScalarVariable name="u_r[452]" valueReference="800451" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1195 -->
    <ScalarVariable name="u_r[453]" valueReference="800452" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1196 -->
    <ScalarVariable name="u_r[454]" valueReference="800453" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1197 -->
    <ScalarVariable name="u_r[455]" valueReference="800454" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1198 -->
    <ScalarVariable name="u_r[456]" valueReference="800455" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1199 -->
    <ScalarVariable name="u_r[457]" valueReference="800456" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1200 -->
    <ScalarVariable name="u_r[458]" valueReference="800457" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1201 -->
    <ScalarVariable name="u_r[459]" valueReference="800458" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1202 -->
    <ScalarVariable name="u_r[460]" valueReference="800459" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1203 -->
    <ScalarVariable name="u_r[461]" valueReference="800460" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1204 -->
    <ScalarVariable name="u_r[462]" valueReference="800461" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1205 -->
    <ScalarVariable name="u_r[463]" valueReference="800462" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1206 -->
    <ScalarVariable name="u_r[464]" valueReference="800463" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1207 -->
    <ScalarVariable name="u_r[465]" valueReference="800464" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1208 -->
    <ScalarVariable name="u_r[466]" valueReference="800465" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1209 -->
    <ScalarVariable name="u_r[467]" valueReference="800466" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1210 -->
    <ScalarVariable name="u_r[468]" valueReference="800467" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1211 -->
    <ScalarVariable name="u_r[469]" valueReference="800468" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1212 -->
    <ScalarVariable name="u_r[470]" valueReference="800469" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1213 -->
    <ScalarVariable name="u_r[471]" valueReference="800470" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1214 -->
    <ScalarVariable name="u_r[472]" valueReference="800471" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1215 -->
    <ScalarVariable name="u_r[473]" valueReference="800472" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1216 -->
    <ScalarVariable name="u_r[474]" valueReference="800473" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1217 -->
    <ScalarVariable name="u_r[475]" valueReference="800474" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1218 -->
    <ScalarVariable name="u_r[476]" valueReference="800475" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1219 -->
    <ScalarVariable name="u_r[477]" valueReference="800476" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1220 -->
    <ScalarVariable name="u_r[478]" valueReference="800477" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1221 -->
    <ScalarVariable name="u_r[479]" valueReference="800478" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1222 -->
    <ScalarVariable name="u_r[480]" valueReference="800479" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1223 -->
    <ScalarVariable name="u_r[481]" valueReference="800480" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1224 -->
    <ScalarVariable name="u_r[482]" valueReference="800481" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1225 -->
    <ScalarVariable name="u_r[483]" valueReference="800482" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1226 -->
    <ScalarVariable name="u_r[484]" valueReference="800483" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1227 -->
    <ScalarVariable name="u_r[485]" valueReference="800484" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1228 -->
    <ScalarVariable name="u_r[486]" valueReference="800485" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1229 -->
    <ScalarVariable name="u_r[487]" valueReference="800486" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1230 -->
    <ScalarVariable name="u_r[488]" valueReference="800487" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1231 -->
    <ScalarVariable name="u_r[489]" valueReference="800488" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1232 -->
    <ScalarVariable name="u_r[490]" valueReference="800489" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1233 -->
    <ScalarVariable name="u_r[491]" valueReference="800490" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1234 -->
    <ScalarVariable name="u_r[492]" valueReference="800491" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1235 -->
    <ScalarVariable name="u_r[493]" valueReference="800492" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1236 -->
    <ScalarVariable name="u_r[494]" valueReference="800493" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1237 -->
    <ScalarVariable name="u_r[495]" valueReference="800494" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1238 -->
    <ScalarVariable name="u_r[496]" valueReference="800495" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1239 -->
    <ScalarVariable name="u_r[497]" valueReference="800496" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1240 -->
    <ScalarVariable name="u_r[498]" valueReference="800497" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1241 -->
    <ScalarVariable name="u_r[499]" valueReference="800498" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1242 -->
    <ScalarVariable name="u_r[500]" valueReference="800499" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1243 -->
    <ScalarVariable name="u_r[501]" valueReference="800500" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1244 -->
    <ScalarVariable name="u_r[502]" valueReference="800501" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1245 -->
    <ScalarVariable name="u_r[503]" valueReference="800502" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1246 -->
    <ScalarVariable name="u_r[504]" valueReference="800503" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1247 -->
    <ScalarVariable name="u_r[505]" valueReference="800504" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1248 -->
    <ScalarVariable name="u_r[506]" valueReference="800505" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1249 -->
    <ScalarVariable name="u_r[507]" valueReference="800506" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1250 -->
    <ScalarVariable name="u_r[508]" valueReference="800507" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1251 -->
    <ScalarVariable name="u_r[509]" valueReference="800508" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1252 -->
    <ScalarVariable name="u_r[510]" valueReference="800509" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1253 -->
    <ScalarVariable name="u_r[511]" valueReference="800510" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1254 -->
    <ScalarVariable name="u_r[512]" valueReference="800511" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1255 -->
    <ScalarVariable name="u_r[513]" valueReference="800512" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1256 -->
    <ScalarVariable name="u_r[514]" valueReference="800513" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1257 -->
    <ScalarVariable name="u_r[515]" valueReference="800514" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1258 -->
    <ScalarVariable name="u_r[516]" valueReference="800515" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1259 -->
    <ScalarVariable name="u_r[517]" valueReference="800516" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1260 -->
    <ScalarVariable name="u_r[518]" valueReference="800517" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1261 -->
    <ScalarVariable name="u_r[519]" valueReference="800518" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1262 -->
    <ScalarVariable name="u_r[520]" valueReference="800519" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1263 -->
    <ScalarVariable name="u_r[521]" valueReference="800520" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1264 -->
    <ScalarVariable name="u_r[522]" valueReference="800521" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1265 -->
    <ScalarVariable name="u_r[523]" valueReference="800522" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1266 -->
    <ScalarVariable name="u_r[524]" valueReference="800523" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1267 -->
    <ScalarVariable name="u_r[525]" valueReference="800524" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1268 -->
    <ScalarVariable name="u_r[526]" valueReference="800525" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1269 -->
    <ScalarVariable name="u_r[527]" valueReference="800526" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1270 -->
    <ScalarVariable name="u_r[528]" valueReference="800527" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1271 -->
    <ScalarVariable name="u_r[529]" valueReference="800528" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1272 -->
    <ScalarVariable name="u_r[530]" valueReference="800529" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1273 -->
    <ScalarVariable name="u_r[531]" valueReference="800530" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1274 -->
    <ScalarVariable name="u_r[532]" valueReference="800531" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1275 -->
    <ScalarVariable name="u_r[533]" valueReference="800532" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1276 -->
    <ScalarVariable name="u_z[1]" valueReference="900000" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1277 -->
    <ScalarVariable name="u_z[2]" valueReference="900001" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1278 -->
    <ScalarVariable name="u_z[3]" valueReference="900002" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1279 -->
    <ScalarVariable name="u_z[4]" valueReference="900003" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1280 -->
    <ScalarVariable name="u_z[5]" valueReference="900004" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1281 -->
    <ScalarVariable name="u_z[6]" valueReference="900005" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1282 -->
    <ScalarVariable name="u_z[7]" valueReference="900006" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1283 -->
    <ScalarVariable name="u_z[8]" valueReference="900007" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1284 -->
    <ScalarVariable name="u_z[9]" valueReference="900008" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1285 -->
    <ScalarVariable name="u_z[10]" valueReference="900009" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1286 -->
    <ScalarVariable name="u_z[11]" valueReference="900010" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1287 -->
    <ScalarVariable name="u_z[12]" valueReference="900011" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1288 -->
    <ScalarVariable name="u_z[13]" valueReference="900012" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1289 -->
    <ScalarVariable name="u_z[14]" valueReference="900013" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1290 -->
    <ScalarVariable name="u_z[15]" valueReference="900014" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1291 -->
    <ScalarVariable name="u_z[16]" valueReference="900015" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1292 -->
    <ScalarVariable name="u_z[17]" valueReference="900016" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1293 -->
    <ScalarVariable name="u_z[18]" valueReference="900017" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1294 -->
    <ScalarVariable name="u_z[19]" valueReference="900018" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1295 -->
    <ScalarVariable name="u_z[20]" valueReference="900019" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1296 -->
    <ScalarVariable name="u_z[21]" valueReference="900020" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1297 -->
    <ScalarVariable name="u_z[22]" valueReference="900021" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1298 -->
    <ScalarVariable name="u_z[23]" valueReference="900022" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1299 -->
    <ScalarVariable name="u_z[24]" valueReference="900023" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1300 -->
    <ScalarVariable name="u_z[25]" valueReference="900024" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1301 -->
    <ScalarVariable name="u_z[26]" valueReference="900025" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1302 -->
    <ScalarVariable name="u_z[27]" valueReference="900026" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1303 -->
    <ScalarVariable name="u_z[28]" valueReference="900027" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1304 -->
    <ScalarVariable name="u_z[29]" valueReference="900028" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1305 -->
    <ScalarVariable name="u_z[30]" valueReference="900029" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1306 -->
    <ScalarVariable name="u_z[31]" valueReference="900030" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1307 -->
    <ScalarVariable name="u_z[32]" valueReference="900031" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1308 -->
    <ScalarVariable name="u_z[33]" valueReference="900032" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1309 -->
    <ScalarVariable name="u_z[34]" valueReference="900033" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1310 -->
    <ScalarVariable name="u_z[35]" valueReference="900034" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1311 -->
    <ScalarVariable name="u_z[36]" valueReference="900035" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1312 -->
    <ScalarVariable name="u_z[37]" valueReference="900036" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1313 -->
    <ScalarVariable name="u_z[38]" valueReference="900037" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1314 -->
    <ScalarVariable name="u_z[39]" valueReference="900038" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1315 -->
    <ScalarVariable name="u_z[40]" valueReference="900039" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1316 -->
    <ScalarVariable name="u_z[41]" valueReference="900040" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1317 -->
    <ScalarVariable name="u_z[42]" valueReference="900041" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1318 -->
    <ScalarVariable name="u_z[43]" valueReference="900042" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1319 -->
    <ScalarVariable name="u_z[44]" valueReference="900043" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1320 -->
    <ScalarVariable name="u_z[45]" valueReference="900044" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1321 -->
    <ScalarVariable name="u_z[46]" valueReference="900045" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1322 -->
    <ScalarVariable name="u_z[47]" valueReference="900046" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1323 -->
    <ScalarVariable name="u_z[48]" valueReference="900047" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1324 -->
    <ScalarVariable name="u_z[49]" valueReference="900048" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1325 -->
    <ScalarVariable name="u_z[50]" valueReference="900049" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1326 -->
    <ScalarVariable name="u_z[51]" valueReference="900050" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1327 -->
    <ScalarVariable name="u_z[52]" valueReference="900051" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1328 -->
    <ScalarVariable name="u_z[53]" valueReference="900052" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1329 -->
    <ScalarVariable name="u_z[54]" valueReference="900053" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1330 -->
    <ScalarVariable name="u_z[55]" valueReference="900054" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1331 -->
    <ScalarVariable name="u_z[56]" valueReference="900055" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1332 -->
    <ScalarVariable name="u_z[57]" valueReference="900056" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1333 -->
    <ScalarVariable name="u_z[58]" valueReference="900057" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1334 -->
    <ScalarVariable name="u_z[59]" valueReference="900058" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1335 -->
    <ScalarVariable name="u_z[60]" valueReference="900059" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1336 -->
    <ScalarVariable name="u_z[61]" valueReference="900060" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1337 -->
    <ScalarVariable name="u_z[62]" valueReference="900061" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1338 -->
    <ScalarVariable name="u_z[63]" valueReference="900062" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1339 -->
    <ScalarVariable name="u_z[64]" valueReference="900063" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1340 -->
    <ScalarVariable name="u_z[65]" valueReference="900064" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1341 -->
    <ScalarVariable name="u_z[66]" valueReference="900065" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1342 -->
    <ScalarVariable name="u_z[67]" valueReference="900066" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1343 -->
    <ScalarVariable name="u_z[68]" valueReference="900067" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1344 -->
    <ScalarVariable name="u_z[69]" valueReference="900068" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1345 -->
    <ScalarVariable name="u_z[70]" valueReference="900069" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1346 -->
    <ScalarVariable name="u_z[71]" valueReference="900070" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1347 -->
    <ScalarVariable name="u_z[72]" valueReference="900071" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1348 -->
    <ScalarVariable name="u_z[73]" valueReference="900072" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1349 -->
    <ScalarVariable name="u_z[74]" valueReference="900073" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1350 -->
    <ScalarVariable name="u_z[75]" valueReference="900074" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1351 -->
    <ScalarVariable name="u_z[76]" valueReference="900075" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1352 -->
    <ScalarVariable name="u_z[77]" valueReference="900076" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1353 -->
    <ScalarVariable name="u_z[78]" valueReference="900077" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1354 -->
    <ScalarVariable name="u_z[79]" valueReference="900078" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1355 -->
    <ScalarVariable name="u_z[80]" valueReference="900079" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1356 -->
    <ScalarVariable name="u_z[81]" valueReference="900080" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1357 -->
    <ScalarVariable name="u_z[82]" valueReference="900081" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1358 -->
    <ScalarVariable name="u_z[83]" valueReference="900082" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1359 -->
    <ScalarVariable name="u_z[84]" valueReference="900083" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1360 -->
    <ScalarVariable name="u_z[85]" valueReference="900084" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1361 -->
    <ScalarVariable name="u_z[86]" valueReference="900085" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1362 -->
    <ScalarVariable name="u_z[87]" valueReference="900086" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1363 -->
    <ScalarVariable name="u_z[88]" valueReference="900087" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1364 -->
    <ScalarVariable name="u_z[89]" valueReference="900088" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1365 -->
    <ScalarVariable name="u_z[90]" valueReference="900089" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1366 -->
    <ScalarVariable name="u_z[91]" valueReference="900090" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1367 -->
    <ScalarVariable name="u_z[92]" valueReference="900091" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1368 -->
    <ScalarVariable name="u_z[93]" valueReference="900092" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1369 -->
    <ScalarVariable name="u_z[94]" valueReference="900093" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1370 -->
    <ScalarVariable name="u_z[95]" valueReference="900094" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1371 -->
    <ScalarVariable name="u_z[96]" valueReference="900095" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1372 -->
    <ScalarVariable name="u_z[97]" valueReference="900096" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1373 -->
    <ScalarVariable name="u_z[98]" valueReference="900097" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1374 -->
    <ScalarVariable name="u_z[99]" valueReference="900098" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1375 -->
    <ScalarVariable name="u_z[100]" valueReference="900099" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1376 -->
    <ScalarVariable name="u_z[101]" valueReference="900100" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1377 -->
    <ScalarVariable name="u_z[102]" valueReference="900101" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1378 -->
    <ScalarVariable name="u_z[103]" valueReference="900102" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1379 -->
    <ScalarVariable name="u_z[104]" valueReference="900103" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1380 -->
    <ScalarVariable name="u_z[105]" valueReference="900104" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1381 -->
    <ScalarVariable name="u_z[106]" valueReference="900105" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1382 -->
    <ScalarVariable name="u_z[107]" valueReference="900106" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1383 -->
    <ScalarVariable name="u_z[108]" valueReference="900107" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1384 -->
    <ScalarVariable name="u_z[109]" valueReference="900108" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1385 -->
    <ScalarVariable name="u_z[110]" valueReference="900109" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1386 -->
    <ScalarVariable name="u_z[111]" valueReference="900110" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1387 -->
    <ScalarVariable name="u_z[112]" valueReference="900111" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1388 -->
    <ScalarVariable name="u_z[113]" valueReference="900112" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1389 -->
    <ScalarVariable name="u_z[114]" valueReference="900113" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1390 -->
    <ScalarVariable name="u_z[115]" valueReference="900114" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1391 -->
    <ScalarVariable name="u_z[116]" valueReference="900115" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1392 -->
    <ScalarVariable name="u_z[117]" valueReference="900116" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1393 -->
    <ScalarVariable name="u_z[118]" valueReference="900117" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1394 -->
    <ScalarVariable name="u_z[119]" valueReference="900118" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1395 -->
    <ScalarVariable name="u_z[120]" valueReference="900119" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1396 -->
    <ScalarVariable name="u_z[121]" valueReference="900120" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1397 -->
    <ScalarVariable name="u_z[122]" valueReference="900121" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1398 -->
    <ScalarVariable name="u_z[123]" valueReference="900122" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1399 -->
    <ScalarVariable name="u_z[124]" valueReference="900123" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1400 -->
    <ScalarVariable name="u_z[125]" valueReference="900124" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1401 -->
    <ScalarVariable name="u_z[126]" valueReference="900125" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1402 -->
    <ScalarVariable name="u_z[127]" valueReference="900126" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1403 -->
    <ScalarVariable name="u_z[128]" valueReference="900127" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1404 -->
    <ScalarVariable name="u_z[129]" valueReference="900128" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1405 -->
    <ScalarVariable name="u_z[130]" valueReference="900129" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1406 -->
    <ScalarVariable name="u_z[131]" valueReference="900130" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1407 -->
    <ScalarVariable name="u_z[132]" valueReference="900131" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1408 -->
    <ScalarVariable name="u_z[133]" valueReference="900132" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1409 -->
    <ScalarVariable name="u_z[134]" valueReference="900133" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1410 -->
    <ScalarVariable name="u_z[135]" valueReference="900134" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1411 -->
    <ScalarVariable name="u_z[136]" valueReference="900135" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1412 -->
    <ScalarVariable name="u_z[137]" valueReference="900136" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1413 -->
    <ScalarVariable name="u_z[138]" valueReference="900137" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1414 -->
    <ScalarVariable name="u_z[139]" valueReference="900138" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1415 -->
    <ScalarVariable name="u_z[140]" valueReference="900139" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1416 -->
    <ScalarVariable name="u_z[141]" valueReference="900140" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1417 -->
    <ScalarVariable name="u_z[142]" valueReference="900141" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1418 -->
    <ScalarVariable name="u_z[143]" valueReference="900142" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1419 -->
    <ScalarVariable name="u_z[144]" valueReference="900143" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1420 -->
    <ScalarVariable name="u_z[145]" valueReference="900144" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1421 -->
    <ScalarVariable name="u_z[146]" valueReference="900145" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1422 -->
    <ScalarVariable name="u_z[147]" valueReference="900146" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1423 -->
    <ScalarVariable name="u_z[148]" valueReference="900147" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1424 -->
    <ScalarVariable name="u_z[149]" valueReference="900148" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1425 -->
    <ScalarVariable name="u_z[150]" valueReference="900149" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1426 -->
    <ScalarVariable name="u_z[151]" valueReference="900150" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1427 -->
    <ScalarVariable name="u_z[152]" valueReference="900151" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1428 -->
    <ScalarVariable name="u_z[153]" valueReference="900152" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1429 -->
    <ScalarVariable name="u_z[154]" valueReference="900153" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1430 -->
    <ScalarVariable name="u_z[155]" valueReference="900154" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1431 -->
    <ScalarVariable name="u_z[156]" valueReference="900155" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1432 -->
    <ScalarVariable name="u_z[157]" valueReference="900156" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1433 -->
    <ScalarVariable name="u_z[158]" valueReference="900157" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1434 -->
    <ScalarVariable name="u_z[159]" valueReference="900158" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1435 -->
    <ScalarVariable name="u_z[160]" valueReference="900159" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1436 -->
    <ScalarVariable name="u_z[161]" valueReference="900160" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1437 -->
    <ScalarVariable name="u_z[162]" valueReference="900161" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1438 -->
    <ScalarVariable name="u_z[163]" valueReference="900162" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1439 -->
    <ScalarVariable name="u_z[164]" valueReference="900163" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1440 -->
    <ScalarVariable name="u_z[165]" valueReference="900164" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1441 -->
    <ScalarVariable name="u_z[166]" valueReference="900165" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1442 -->
    <ScalarVariable name="u_z[167]" valueReference="900166" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1443 -->
    <ScalarVariable name="u_z[168]" valueReference="900167" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1444 -->
    <ScalarVariable name="u_z[169]" valueReference="900168" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1445 -->
    <ScalarVariable name="u_z[170]" valueReference="900169" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1446 -->
    <ScalarVariable name="u_z[171]" valueReference="900170" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1447 -->
    <ScalarVariable name="u_z[172]" valueReference="900171" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1448 -->
    <ScalarVariable name="u_z[173]" valueReference="900172" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1449 -->
    <ScalarVariable name="u_z[174]" valueReference="900173" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1450 -->
    <ScalarVariable name="u_z[175]" valueReference="900174" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1451 -->
    <ScalarVariable name="u_z[176]" valueReference="900175" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1452 -->
    <ScalarVariable name="u_z[177]" valueReference="900176" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1453 -->
    <ScalarVariable name="u_z[178]" valueReference="900177" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1454 -->
    <ScalarVariable name="u_z[179]" valueReference="900178" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1455 -->
    <ScalarVariable name="u_z[180]" valueReference="900179" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1456 -->
    <ScalarVariable name="u_z[181]" valueReference="900180" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1457 -->
    <ScalarVariable name="u_z[182]" valueReference="900181" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1458 -->
    <ScalarVariable name="u_z[183]" valueReference="900182" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1459 -->
    <ScalarVariable name="u_z[184]" valueReference="900183" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1460 -->
    <ScalarVariable name="u_z[185]" valueReference="900184" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1461 -->
    <ScalarVariable name="u_z[186]" valueReference="900185" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1462 -->
    <ScalarVariable name="u_z[187]" valueReference="900186" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1463 -->
    <ScalarVariable name="u_z[188]" valueReference="900187" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1464 -->
    <ScalarVariable name="u_z[189]" valueReference="900188" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1465 -->
    <ScalarVariable name="u_z[190]" valueReference="900189" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1466 -->
    <ScalarVariable name="u_z[191]" valueReference="900190" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1467 -->
    <ScalarVariable name="u_z[192]" valueReference="900191" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1468 -->
    <ScalarVariable name="u_z[193]" valueReference="900192" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1469 -->
    <ScalarVariable name="u_z[194]" valueReference="900193" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1470 -->
    <ScalarVariable name="u_z[195]" valueReference="900194" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1471 -->
    <ScalarVariable name="u_z[196]" valueReference="900195" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1472 -->
    <ScalarVariable name="u_z[197]" valueReference="900196" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1473 -->
    <ScalarVariable name="u_z[198]" valueReference="900197" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1474 -->
    <ScalarVariable name="u_z[199]" valueReference="900198" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1475 -->
    <ScalarVariable name="u_z[200]" valueReference="900199" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1476 -->
    <ScalarVariable name="u_z[201]" valueReference="900200" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1477 -->
    <ScalarVariable name="u_z[202]" valueReference="900201" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1478 -->
    <ScalarVariable name="u_z[203]" valueReference="900202" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1479 -->
    <ScalarVariable name="u_z[204]" valueReference="900203" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1480 -->
    <ScalarVariable name="u_z[205]" valueReference="900204" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1481 -->
    <ScalarVariable name="u_z[206]" valueReference="900205" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1482 -->
    <ScalarVariable name="u_z[207]" valueReference="900206" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1483 -->
    <ScalarVariable name="u_z[208]" valueReference="900207" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1484 -->
    <ScalarVariable name="u_z[209]" valueReference="900208" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1485 -->
    <ScalarVariable name="u_z[210]" valueReference="900209" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1486 -->
    <ScalarVariable name="u_z[211]" valueReference="900210" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1487 -->
    <ScalarVariable name="u_z[212]" valueReference="900211" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1488 -->
    <ScalarVariable name="u_z[213]" valueReference="900212" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1489 -->
    <ScalarVariable name="u_z[214]" valueReference="900213" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1490 -->
    <ScalarVariable name="u_z[215]" valueReference="900214" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1491 -->
    <ScalarVariable name="u_z[216]" valueReference="900215" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1492 -->
    <ScalarVariable name="u_z[217]" valueReference="900216" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1493 -->
    <ScalarVariable name="u_z[218]" valueReference="900217" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1494 -->
    <ScalarVariable name="u_z[219]" valueReference="900218" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1495 -->
    <ScalarVariable name="u_z[220]" valueReference="900219" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1496 -->
    <ScalarVariable name="u_z[221]" valueReference="900220" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1497 -->
    <ScalarVariable name="u_z[222]" valueReference="900221" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1498 -->
    <ScalarVariable name="u_z[223]" valueReference="900222" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1499 -->
    <ScalarVariable name="u_z[224]" valueReference="900223" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1500 -->
    <ScalarVariable name="u_z[225]" valueReference="900224" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1501 -->
    <ScalarVariable name="u_z[226]" valueReference="900225" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1502 -->
    <ScalarVariable name="u_z[227]" valueReference="900226" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1503 -->
    <ScalarVariable name="u_z[228]" valueReference="900227" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1504 -->
    <ScalarVariable name="u_z[229]" valueReference="900228" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1505 -->
    <ScalarVariable name="u_z[230]" valueReference="900229" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1506 -->
    <ScalarVariable name="u_z[231]" valueReference="900230" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1507 -->
    <ScalarVariable name="u_z[232]" valueReference="900231" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1508 -->
    <ScalarVariable name="u_z[233]" valueReference="900232" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1509 -->
    <ScalarVariable name="u_z[234]" valueReference="900233" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1510 -->
    <ScalarVariable name="u_z[235]" valueReference="900234" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1511 -->
    <ScalarVariable name="u_z[236]" valueReference="900235" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1512 -->
    <ScalarVariable name="u_z[237]" valueReference="900236" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1513 -->
    <ScalarVariable name="u_z[238]" valueReference="900237" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1514 -->
    <ScalarVariable name="u_z[239]" valueReference="900238" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1515 -->
    <ScalarVariable name="u_z[240]" valueReference="900239" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1516 -->
    <ScalarVariable name="u_z[241]" valueReference="900240" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1517 -->
    <ScalarVariable name="u_z[242]" valueReference="900241" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1518 -->
    <ScalarVariable name="u_z[243]" valueReference="900242" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1519 -->
    <ScalarVariable name="u_z[244]" valueReference="900243" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1520 -->
    <ScalarVariable name="u_z[245]" valueReference="900244" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1521 -->
    <ScalarVariable name="u_z[246]" valueReference="900245" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1522 -->
    <ScalarVariable name="u_z[247]" valueReference="900246" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1523 -->
    <ScalarVariable name="u_z[248]" valueReference="900247" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1524 -->
    <ScalarVariable name="u_z[249]" valueReference="900248" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1525 -->
    <ScalarVariable name="u_z[250]" valueReference="900249" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1526 -->
    <ScalarVariable name="u_z[251]" valueReference="900250" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1527 -->
    <ScalarVariable name="u_z[252]" valueReference="900251" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1528 -->
    <ScalarVariable name="u_z[253]" valueReference="900252" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1529 -->
    <ScalarVariable name="u_z[254]" valueReference="900253" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1530 -->
    <ScalarVariable name="u_z[255]" valueReference="900254" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1531 -->
    <ScalarVariable name="u_z[256]" valueReference="900255" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1532 -->
    <ScalarVariable name="u_z[257]" valueReference="900256" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1533 -->
    <ScalarVariable name="u_z[258]" valueReference="900257" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1534 -->
    <ScalarVariable name="u_z[259]" valueReference="900258" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1535 -->
    <ScalarVariable name="u_z[260]" valueReference="900259" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1536 -->
    <ScalarVariable name="u_z[261]" valueReference="900260" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1537 -->
    <ScalarVariable name="u_z[262]" valueReference="900261" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1538 -->
    <ScalarVariable name="u_z[263]" valueReference="900262" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1539 -->
    <ScalarVariable name="u_z[264]" valueReference="900263" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1540 -->
    <ScalarVariable name="u_z[265]" valueReference="900264" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1541 -->
    <ScalarVariable name="u_z[266]" valueReference="900265" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1542 -->
    <ScalarVariable name="u_z[267]" valueReference="900266" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1543 -->
    <ScalarVariable name="u_z[268]" valueReference="900267" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1544 -->
    <ScalarVariable name="u_z[269]" valueReference="900268" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1545 -->
    <ScalarVariable name="u_z[270]" valueReference="900269" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1546 -->
    <ScalarVariable name="u_z[271]" valueReference="900270" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1547 -->
    <ScalarVariable name="u_z[272]" valueReference="900271" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1548 -->
    <ScalarVariable name="u_z[273]" valueReference="900272" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1549 -->
    <ScalarVariable name="u_z[274]" valueReference="900273" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1550 -->
    <ScalarVariable name="u_z[275]" valueReference="900274" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1551 -->
    <ScalarVariable name="u_z[276]" valueReference="900275" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1552 -->
    <ScalarVariable name="u_z[277]" valueReference="900276" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1553 -->
    <ScalarVariable name="u_z[278]" valueReference="900277" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1554 -->
    <ScalarVariable name="u_z[279]" valueReference="900278" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1555 -->
    <ScalarVariable name="u_z[280]" valueReference="900279" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1556 -->
    <ScalarVariable name="u_z[281]" valueReference="900280" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1557 -->
    <ScalarVariable name="u_z[282]" valueReference="900281" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1558 -->
    <ScalarVariable name="u_z[283]" valueReference="900282" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1559 -->
    <ScalarVariable name="u_z[284]" valueReference="900283" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1560 -->
    <ScalarVariable name="u_z[285]" valueReference="900284" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1561 -->
    <ScalarVariable name="u_z[286]" valueReference="900285" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1562 -->
    <ScalarVariable name="u_z[287]" valueReference="900286" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1563 -->
    <ScalarVariable name="u_z[288]" valueReference="900287" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1564 -->
    <ScalarVariable name="u_z[289]" valueReference="900288" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1565 -->
    <ScalarVariable name="u_z[290]" valueReference="900289" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1566 -->
    <ScalarVariable name="u_z[291]" valueReference="900290" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1567 -->
    <ScalarVariable name="u_z[292]" valueReference="900291" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1568 -->
    <ScalarVariable name="u_z[293]" valueReference="900292" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1569 -->
    <ScalarVariable name="u_z[294]" valueReference="900293" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1570 -->
    <ScalarVariable name="u_z[295]" valueReference="900294" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1571 -->
    <ScalarVariable name="u_z[296]" valueReference="900295" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1572 -->
    <ScalarVariable name="u_z[297]" valueReference="900296" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1573 -->
    <ScalarVariable name="u_z[298]" valueReference="900297" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1574 -->
    <ScalarVariable name="u_z[299]" valueReference="900298" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1575 -->
    <ScalarVariable name="u_z[300]" valueReference="900299" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1576 -->
    <ScalarVariable name="u_z[301]" valueReference="900300" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1577 -->
    <ScalarVariable name="u_z[302]" valueReference="900301" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1578 -->
    <ScalarVariable name="u_z[303]" valueReference="900302" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1579 -->
    <ScalarVariable name="u_z[304]" valueReference="900303" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1580 -->
    <ScalarVariable name="u_z[305]" valueReference="900304" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1581 -->
    <ScalarVariable name="u_z[306]" valueReference="900305" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1582 -->
    <ScalarVariable name="u_z[307]" valueReference="900306" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1583 -->
    <ScalarVariable name="u_z[308]" valueReference="900307" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1584 -->
    <ScalarVariable name="u_z[309]" valueReference="900308" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1585 -->
    <ScalarVariable name="u_z[310]" valueReference="900309" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1586 -->
    <ScalarVariable name="u_z[311]" valueReference="900310" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1587 -->
    <ScalarVariable name="u_z[312]" valueReference="900311" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1588 -->
    <ScalarVariable name="u_z[313]" valueReference="900312" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1589 -->
    <ScalarVariable name="u_z[314]" valueReference="900313" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1590 -->
    <ScalarVariable name="u_z[315]" valueReference="900314" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1591 -->
    <ScalarVariable name="u_z[316]" valueReference="900315" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1592 -->
    <ScalarVariable name="u_z[317]" valueReference="900316" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1593 -->
    <ScalarVariable name="u_z[318]" valueReference="900317" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1594 -->
    <ScalarVariable name="u_z[319]" valueReference="900318" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1595 -->
    <ScalarVariable name="u_z[320]" valueReference="900319" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1596 -->
    <ScalarVariable name="u_z[321]" valueReference="900320" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1597 -->
    <ScalarVariable name="u_z[322]" valueReference="900321" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1598 -->
    <ScalarVariable name="u_z[323]" valueReference="900322" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1599 -->
    <ScalarVariable name="u_z[324]" valueReference="900323" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1600 -->
    <ScalarVariable name="u_z[325]" valueReference="900324" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1601 -->
    <ScalarVariable name="u_z[326]" valueReference="900325" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1602 -->
    <ScalarVariable name="u_z[327]" valueReference="900326" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1603 -->
    <ScalarVariable name="u_z[328]" valueReference="900327" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1604 -->
    <ScalarVariable name="u_z[329]" valueReference="900328" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1605 -->
    <ScalarVariable name="u_z[330]" valueReference="900329" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1606 -->
    <ScalarVariable name="u_z[331]" valueReference="900330" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1607 -->
    <ScalarVariable name="u_z[332]" valueReference="900331" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1608 -->
    <ScalarVariable name="u_z[333]" valueReference="900332" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1609 -->
    <ScalarVariable name="u_z[334]" valueReference="900333" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1610 -->
    <ScalarVariable name="u_z[335]" valueReference="900334" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1611 -->
    <ScalarVariable name="u_z[336]" valueReference="900335" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1612 -->
    <ScalarVariable name="u_z[337]" valueReference="900336" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1613 -->
    <ScalarVariable name="u_z[338]" valueReference="900337" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1614 -->
    <ScalarVariable name="u_z[339]" valueReference="900338" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1615 -->
    <ScalarVariable name="u_z[340]" valueReference="900339" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1616 -->
    <ScalarVariable name="u_z[341]" valueReference="900340" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1617 -->
    <ScalarVariable name="u_z[342]" valueReference="900341" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1618 -->
    <ScalarVariable name="u_z[343]" valueReference="900342" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1619 -->
    <ScalarVariable name="u_z[344]" valueReference="900343" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1620 -->
    <ScalarVariable name="u_z[345]" valueReference="900344" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1621 -->
    <ScalarVariable name="u_z[346]" valueReference="900345" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1622 -->
    <ScalarVariable name="u_z[347]" valueReference="900346" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1623 -->
    <ScalarVariable name="u_z[348]" valueReference="900347" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1624 -->
    <ScalarVariable name="u_z[349]" valueReference="900348" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1625 -->
    <ScalarVariable name="u_z[350]" valueReference="900349" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1626 -->
    <ScalarVariable name="u_z[351]" valueReference="900350" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1627 -->
    <ScalarVariable name="u_z[352]" valueReference="900351" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1628 -->
    <ScalarVariable name="u_z[353]" valueReference="900352" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1629 -->
    <ScalarVariable name="u_z[354]" valueReference="900353" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1630 -->
    <ScalarVariable name="u_z[355]" valueReference="900354" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1631 -->
    <ScalarVariable name="u_z[356]" valueReference="900355" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1632 -->
    <ScalarVariable name="u_z[357]" valueReference="900356" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1633 -->
    <ScalarVariable name="u_z[358]" valueReference="900357" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1634 -->
    <ScalarVariable name="u_z[359]" valueReference="900358" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1635 -->
    <ScalarVariable name="u_z[360]" valueReference="900359" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1636 -->
    <ScalarVariable name="u_z[361]" valueReference="900360" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1637 -->
    <ScalarVariable name="u_z[362]" valueReference="900361" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1638 -->
    <ScalarVariable name="u_z[363]" valueReference="900362" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1639 -->
    <ScalarVariable name="u_z[364]" valueReference="900363" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1640 -->
    <ScalarVariable name="u_z[365]" valueReference="900364" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1641 -->
    <ScalarVariable name="u_z[366]" valueReference="900365" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1642 -->
    <ScalarVariable name="u_z[367]" valueReference="900366" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1643 -->
    <ScalarVariable name="u_z[368]" valueReference="900367" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1644 -->
    <ScalarVariable name="u_z[369]" valueReference="900368" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1645 -->
    <ScalarVariable name="u_z[370]" valueReference="900369" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1646 -->
    <ScalarVariable name="u_z[371]" valueReference="900370" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1647 -->
    <ScalarVariable name="u_z[372]" valueReference="900371" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1648 -->
    <ScalarVariable name="u_z[373]" valueReference="900372" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1649 -->
    <ScalarVariable name="u_z[374]" valueReference="900373" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1650 -->
    <ScalarVariable name="u_z[375]" valueReference="900374" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1651 -->
    <ScalarVariable name="u_z[376]" valueReference="900375" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1652 -->
    <ScalarVariable name="u_z[377]" valueReference="900376" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1653 -->
    <ScalarVariable name="u_z[378]" valueReference="900377" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1654 -->
    <ScalarVariable name="u_z[379]" valueReference="900378" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1655 -->
    <ScalarVariable name="u_z[380]" valueReference="900379" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1656 -->
    <ScalarVariable name="u_z[381]" valueReference="900380" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1657 -->
    <ScalarVariable name="u_z[382]" valueReference="900381" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1658 -->
    <ScalarVariable name="u_z[383]" valueReference="900382" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1659 -->
    <ScalarVariable name="u_z[384]" valueReference="900383" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1660 -->
    <ScalarVariable name="u_z[385]" valueReference="900384" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1661 -->
    <ScalarVariable name="u_z[386]" valueReference="900385" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1662 -->
    <ScalarVariable name="u_z[387]" valueReference="900386" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1663 -->
    <ScalarVariable name="u_z[388]" valueReference="900387" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1664 -->
    <ScalarVariable name="u_z[389]" valueReference="900388" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1665 -->
    <ScalarVariable name="u_z[390]" valueReference="900389" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1666 -->
    <ScalarVariable name="u_z[391]" valueReference="900390" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1667 -->
    <ScalarVariable name="u_z[392]" valueReference="900391" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1668 -->
    <ScalarVariable name="u_z[393]" valueReference="900392" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1669 -->
    <ScalarVariable name="u_z[394]" valueReference="900393" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1670 -->
    <ScalarVariable name="u_z[395]" valueReference="900394" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1671 -->
    <ScalarVariable name="u_z[396]" valueReference="900395" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1672 -->
    <ScalarVariable name="u_z[397]" valueReference="900396" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1673 -->
    <ScalarVariable name="u_z[398]" valueReference="900397" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1674 -->
    <ScalarVariable name="u_z[399]" valueReference="900398" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1675 -->
    <ScalarVariable name="u_z[400]" valueReference="900399" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1676 -->
    <ScalarVariable name="u_z[401]" valueReference="900400" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1677 -->
    <ScalarVariable name="u_z[402]" valueReference="900401" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1678 -->
    <ScalarVariable name="u_z[403]" valueReference="900402" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1679 -->
    <ScalarVariable name="u_z[404]" valueReference="900403" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1680 -->
    <ScalarVariable name="u_z[405]" valueReference="900404" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1681 -->
    <ScalarVariable name="u_z[406]" valueReference="900405" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1682 -->
    <ScalarVariable name="u_z[407]" valueReference="900406" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1683 -->
    <ScalarVariable name="u_z[408]" valueReference="900407" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1684 -->
    <ScalarVariable name="u_z[409]" valueReference="900408" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1685 -->
    <ScalarVariable name="u_z[410]" valueReference="900409" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1686 -->
    <ScalarVariable name="u_z[411]" valueReference="900410" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1687 -->
    <ScalarVariable name="u_z[412]" valueReference="900411" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1688 -->
    <ScalarVariable name="u_z[413]" valueReference="900412" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1689 -->
    <ScalarVariable name="u_z[414]" valueReference="900413" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1690 -->
    <ScalarVariable name="u_z[415]" valueReference="900414" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1691 -->
    <ScalarVariable name="u_z[416]" valueReference="900415" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1692 -->
    <ScalarVariable name="u_z[417]" valueReference="900416" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1693 -->
    <ScalarVariable name="u_z[418]" valueReference="900417" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1694 -->
    <ScalarVariable name="u_z[419]" valueReference="900418" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1695 -->
    <ScalarVariable name="u_z[420]" valueReference="900419" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1696 -->
    <ScalarVariable name="u_z[421]" valueReference="900420" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1697 -->
    <ScalarVariable name="u_z[422]" valueReference="900421" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1698 -->
    <ScalarVariable name="u_z[423]" valueReference="900422" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1699 -->
    <ScalarVariable name="u_z[424]" valueReference="900423" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1700 -->
    <ScalarVariable name="u_z[425]" valueReference="900424" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1701 -->
    <ScalarVariable name="u_z[426]" valueReference="900425" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1702 -->
    <ScalarVariable name="u_z[427]" valueReference="900426" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1703 -->
    <ScalarVariable name="u_z[428]" valueReference="900427" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1704 -->
    <ScalarVariable name="u_z[429]" valueReference="900428" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1705 -->
    <ScalarVariable name="u_z[430]" valueReference="900429" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1706 -->
    <ScalarVariable name="u_z[431]" valueReference="900430" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1707 -->
    <ScalarVariable name="u_z[432]" valueReference="900431" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1708 -->
    <ScalarVariable name="u_z[433]" valueReference="900432" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1709 -->
    <ScalarVariable name="u_z[434]" valueReference="900433" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1710 -->
    <ScalarVariable name="u_z[435]" valueReference="900434" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1711 -->
    <ScalarVariable name="u_z[436]" valueReference="900435" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1712 -->
    <ScalarVariable name="u_z[437]" valueReference="900436" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1713 -->
    <ScalarVariable name="u_z[438]" valueReference="900437" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1714 -->
    <ScalarVariable name="u_z[439]" valueReference="900438" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1715 -->
    <ScalarVariable name="u_z[440]" valueReference="900439" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1716 -->
    <ScalarVariable name="u_z[441]" valueReference="900440" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1717 -->
    <ScalarVariable name="u_z[442]" valueReference="900441" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1718 -->
    <ScalarVariable name="u_z[443]" valueReference="900442" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1719 -->
    <ScalarVariable name="u_z[444]" valueReference="900443" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1720 -->
    <ScalarVariable name="u_z[445]" valueReference="900444" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1721 -->
    <ScalarVariable name="u_z[446]" valueReference="900445" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1722 -->
    <ScalarVariable name="u_z[447]" valueReference="900446" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1723 -->
    <ScalarVariable name="u_z[448]" valueReference="900447" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1724 -->
    <ScalarVariable name="u_z[449]" valueReference="900448" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1725 -->
    <ScalarVariable name="u_z[450]" valueReference="900449" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1726 -->
    <ScalarVariable name="u_z[451]" valueReference="900450" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1727 -->
    <ScalarVariable name="u_z[452]" valueReference="900451" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1728 -->
    <ScalarVariable name="u_z[453]" valueReference="900452" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1729 -->
    <ScalarVariable name="u_z[454]" valueReference="900453" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1730 -->
    <ScalarVariable name="u_z[455]" valueReference="900454" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1731 -->
    <ScalarVariable name="u_z[456]" valueReference="900455" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1732 -->
    <ScalarVariable name="u_z[457]" valueReference="900456" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1733 -->
    <ScalarVariable name="u_z[458]" valueReference="900457" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1734 -->
    <ScalarVariable name="u_z[459]" valueReference="900458" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1735 -->
    <ScalarVariable name="u_z[460]" valueReference="900459" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1736 -->
    <ScalarVariable name="u_z[461]" valueReference="900460" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1737 -->
    <ScalarVariable name="u_z[462]" valueReference="900461" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1738 -->
    <ScalarVariable name="u_z[463]" valueReference="900462" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1739 -->
    <ScalarVariable name="u_z[464]" valueReference="900463" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1740 -->
    <ScalarVariable name="u_z[465]" valueReference="900464" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1741 -->
    <ScalarVariable name="u_z[466]" valueReference="900465" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1742 -->
    <ScalarVariable name="u_z[467]" valueReference="900466" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1743 -->
    <ScalarVariable name="u_z[468]" valueReference="900467" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1744 -->
    <ScalarVariable name="u_z[469]" valueReference="900468" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1745 -->
    <ScalarVariable name="u_z[470]" valueReference="900469" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1746 -->
    <ScalarVariable name="u_z[471]" valueReference="900470" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1747 -->
    <ScalarVariable name="u_z[472]" valueReference="900471" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1748 -->
    <ScalarVariable name="u_z[473]" valueReference="900472" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1749 -->
    <ScalarVariable name="u_z[474]" valueReference="900473" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1750 -->
    <ScalarVariable name="u_z[475]" valueReference="900474" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1751 -->
    <ScalarVariable name="u_z[476]" valueReference="900475" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1752 -->
    <ScalarVariable name="u_z[477]" valueReference="900476" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1753 -->
    <ScalarVariable name="u_z[478]" valueReference="900477" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1754 -->
    <ScalarVariable name="u_z[479]" valueReference="900478" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1755 -->
    <ScalarVariable name="u_z[480]" valueReference="900479" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1756 -->
    <ScalarVariable name="u_z[481]" valueReference="900480" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1757 -->
    <ScalarVariable name="u_z[482]" valueReference="900481" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1758 -->
    <ScalarVariable name="u_z[483]" valueReference="900482" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1759 -->
    <ScalarVariable name="u_z[484]" valueReference="900483" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1760 -->
    <ScalarVariable name="u_z[485]" valueReference="900484" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1761 -->
    <ScalarVariable name="u_z[486]" valueReference="900485" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1762 -->
    <ScalarVariable name="u_z[487]" valueReference="900486" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1763 -->
    <ScalarVariable name="u_z[488]" valueReference="900487" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1764 -->
    <ScalarVariable name="u_z[489]" valueReference="900488" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1765 -->
    <ScalarVariable name="u_z[490]" valueReference="900489" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1766 -->
    <ScalarVariable name="u_z[491]" valueReference="900490" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1767 -->
    <ScalarVariable name="u_z[492]" valueReference="900491" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1768 -->
    <ScalarVariable name="u_z[493]" valueReference="900492" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1769 -->
    <ScalarVariable name="u_z[494]" valueReference="900493" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1770 -->
    <ScalarVariable name="u_z[495]" valueReference="900494" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1771 -->
    <ScalarVariable name="u_z[496]" valueReference="900495" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1772 -->
    <ScalarVariable name="u_z[497]" valueReference="900496" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1773 -->
    <ScalarVariable name="u_z[498]" valueReference="900497" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1774 -->
    <ScalarVariable name="u_z[499]" valueReference="900498" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1775 -->
    <ScalarVariable name="u_z[500]" valueReference="900499" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1776 -->
    <ScalarVariable name="u_z[501]" valueReference="900500" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1777 -->
    <ScalarVariable name="u_z[502]" valueReference="900501" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1778 -->
    <ScalarVariable name="u_z[503]" valueReference="900502" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1779 -->
    <ScalarVariable name="u_z[504]" valueReference="900503" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1780 -->
    <ScalarVariable name="u_z[505]" valueReference="900504" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1781 -->
    <ScalarVariable name="u_z[506]" valueReference="900505" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1782 -->
    <ScalarVariable name="u_z[507]" valueReference="900506" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1783 -->
    <ScalarVariable name="u_z[508]" valueReference="900507" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1784 -->
    <ScalarVariable name="u_z[509]" valueReference="900508" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1785 -->
    <ScalarVariable name="u_z[510]" valueReference="900509" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1786 -->
    <ScalarVariable name="u_z[511]" valueReference="900510" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1787 -->
    <ScalarVariable name="u_z[512]" valueReference="900511" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1788 -->
    <ScalarVariable name="u_z[513]" valueReference="900512" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1789 -->
    <ScalarVariable name="u_z[514]" valueReference="900513" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1790 -->
    <ScalarVariable name="u_z[515]" valueReference="900514" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1791 -->
    <ScalarVariable name="u_z[516]" valueReference="900515" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1792 -->
    <ScalarVariable name="u_z[517]" valueReference="900516" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1793 -->
    <ScalarVariable name="u_z[518]" valueReference="900517" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1794 -->
    <ScalarVariable name="u_z[519]" valueReference="900518" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1795 -->
    <ScalarVariable name="u_z[520]" valueReference="900519" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1796 -->
    <ScalarVariable name="u_z[521]" valueReference="900520" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1797 -->
    <ScalarVariable name="u_z[522]" valueReference="900521" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1798 -->
    <ScalarVariable name="u_z[523]" valueReference="900522" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1799 -->
    <ScalarVariable name="u_z[524]" valueReference="900523" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1800 -->
    <ScalarVariable name="u_z[525]" valueReference="900524" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1801 -->
    <ScalarVariable name="u_z[526]" valueReference="900525" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1802 -->
    <ScalarVariable name="u_z[527]" valueReference="900526" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1803 -->
    <ScalarVariable name="u_z[528]" valueReference="900527" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1804 -->
    <ScalarVariable name="u_z[529]" valueReference="900528" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1805 -->
    <ScalarVariable name="u_z[530]" valueReference="900529" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1806 -->
    <ScalarVariable name="u_z[531]" valueReference="900530" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1807 -->
    <ScalarVariable name="u_z[532]" valueReference="900531" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1808 -->
    <ScalarVariable name="u_z[533]" valueReference="900532" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1809 -->
    <ScalarVariable name="step_jacobian" valueReference="3000" description="true: fmi2GetDirectionalDerivative answers d vn[i] / d p[j] of the communication step just taken (the outputs after the step, the inputs held over it); false (the default, FMI 2.0): the derivative at one communication point, zero (an input acts only through the next step, so no output depends on an input)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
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
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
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
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
      <Unknown index="779" dependencies=""/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies=""/>
      <Unknown index="784" dependencies=""/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies=""/>
      <Unknown index="789" dependencies=""/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies=""/>
      <Unknown index="794" dependencies=""/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies=""/>
      <Unknown index="799" dependencies=""/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies=""/>
      <Unknown index="804" dependencies=""/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies=""/>
      <Unknown index="809" dependencies=""/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies=""/>
      <Unknown index="814" dependencies=""/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies=""/>
      <Unknown index="819" dependencies=""/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies=""/>
      <Unknown index="824" dependencies=""/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies=""/>
      <Unknown index="829" dependencies=""/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies=""/>
      <Unknown index="834" dependencies=""/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies=""/>
      <Unknown index="839" dependencies=""/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies=""/>
      <Unknown index="844" dependencies=""/>
      <Unknown index="845" dependencies=""/>
      <Unknown index="846" dependencies=""/>
      <Unknown index="847" dependencies=""/>
      <Unknown index="848" dependencies=""/>
      <Unknown index="849" dependencies=""/>
      <Unknown index="850" dependencies=""/>
      <Unknown index="851" dependencies=""/>
      <Unknown index="852" dependencies=""/>
      <Unknown index="853" dependencies=""/>
      <Unknown index="854" dependencies=""/>
      <Unknown index="855" dependencies=""/>
      <Unknown index="856" dependencies=""/>
      <Unknown index="857" dependencies=""/>
      <Unknown index="858" dependencies=""/>
      <Unknown index="859" dependencies=""/>
      <Unknown index="860" dependencies=""/>
      <Unknown index="861" dependencies=""/>
      <Unknown index="862" dependencies=""/>
      <Unknown index="863" dependencies=""/>
      <Unknown index="864" dependencies=""/>
      <Unknown index="865" dependencies=""/>
      <Unknown index="866" dependencies=""/>
      <Unknown index="867" dependencies=""/>
      <Unknown index="868" dependencies=""/>
      <Unknown index="869" dependencies=""/>
      <Unknown index="870" dependencies=""/>
      <Unknown index="871" dependencies=""/>
      <Unknown index="872" dependencies=""/>
      <Unknown index="873" dependencies=""/>
      <Unknown index="874" dependencies=""/>
      <Unknown index="875" dependencies=""/>
      <Unknown index="876" dependencies=""/>
      <Unknown index="877" dependencies=""/>
      <Unknown index="878" dependencies=""/>
      <Unknown index="879" dependencies=""/>
      <Unknown index="880" dependencies=""/>
      <Unknown index="881" dependencies=""/>
      <Unknown index="882" dependencies=""/>
      <Unknown index="883" dependencies=""/>
      <Unknown index="884" dependencies=""/>
      <Unknown index="885" dependencies=""/>
      <Unknown index="886" dependencies=""/>
      <Unknown index="887" dependencies=""/>
      <Unknown index="888" dependencies=""/>
      <Unknown index="889" dependencies=""/>
      <Unknown index="890" dependencies=""/>
      <Unknown index="891" dependencies=""/>
      <Unknown index="892" dependencies=""/>
      <Unknown index="893" dependencies=""/>
      <Unknown index="894" dependencies=""/>
      <Unknown index="895" dependencies=""/>
      <Unknown index="896" dependencies=""/>
      <Unknown index="897" dependencies=""/>
      <Unknown index="898" dependencies=""/>
      <Unknown index="899" dependencies=""/>
      <Unknown index="900" dependencies=""/>
      <Unknown index="901" dependencies=""/>
      <Unknown index="902" dependencies=""/>
      <Unknown index="903" dependencies=""/>
      <Unknown index="904" dependencies=""/>
      <Unknown index="905" dependencies=""/>
      <Unknown index="906" dependencies=""/>
      <Unknown index="907" dependencies=""/>
      <Unknown index="908" dependencies=""/>
      <Unknown index="909" dependencies=""/>
      <Unknown index="910" dependencies=""/>
      <Unknown index="911" dependencies=""/>
      <Unknown index="912" dependencies=""/>
      <Unknown index="913" dependencies=""/>
      <Unknown index="914" dependencies=""/>
      <Unknown index="915" dependencies=""/>
      <Unknown index="916" dependencies=""/>
      <Unknown index="917" dependencies=""/>
      <Unknown index="918" dependencies=""/>
      <Unknown index="919" dependencies=""/>
      <Unknown index="920" dependencies=""/>
      <Unknown index="921" dependencies=""/>
      <Unknown index="922" dependencies=""/>
      <Unknown index="923" dependencies=""/>
      <Unknown index="924" dependencies=""/>
      <Unknown index="925" dependencies=""/>
      <Unknown index="926" dependencies=""/>
      <Unknown index="927" dependencies=""/>
      <Unknown index="928" dependencies=""/>
      <Unknown index="929" dependencies=""/>
      <Unknown index="930" dependencies=""/>
      <Unknown index="931" dependencies=""/>
      <Unknown index="932" dependencies=""/>
      <Unknown index="933" dependencies=""/>
      <Unknown index="934" dependencies=""/>
      <Unknown index="935" dependencies=""/>
      <Unknown index="936" dependencies=""/>
      <Unknown index="937" dependencies=""/>
      <Unknown index="938" dependencies=""/>
      <Unknown index="939" dependencies=""/>
      <Unknown index="940" dependencies=""/>
      <Unknown index="941" dependencies=""/>
      <Unknown index="942" dependencies=""/>
      <Unknown index="943" dependencies=""/>
      <Unknown index="944" dependencies=""/>
      <Unknown index="945" dependencies=""/>
      <Unknown index="946" dependencies=""/>
      <Unknown index="947" dependencies=""/>
      <Unknown index="948" dependencies=""/>
      <Unknown index="949" dependencies=""/>
      <Unknown index="950" dependencies=""/>
      <Unknown index="951" dependencies=""/>
      <Unknown index="952" dependencies=""/>
      <Unknown index="953" dependencies=""/>
      <Unknown index="954" dependencies=""/>
      <Unknown index="955" dependencies=""/>
      <Unknown index="956" dependencies=""/>
      <Unknown index="957" dependencies=""/>
      <Unknown index="958" dependencies=""/>
      <Unknown index="959" dependencies=""/>
      <Unknown index="960" dependencies=""/>
      <Unknown index="961" dependencies=""/>
      <Unknown index="962" dependencies=""/>
      <Unknown index="963" dependencies=""/>
      <Unknown index="964" dependencies=""/>
      <Unknown index="965" dependencies=""/>
      <Unknown index="966" dependencies=""/>
      <Unknown index="967" dependencies=""/>
      <Unknown index="968" dependencies=""/>
      <Unknown index="969" dependencies=""/>
      <Unknown index="970" dependencies=""/>
      <Unknown index="971" dependencies=""/>
      <Unknown index="972" dependencies=""/>
      <Unknown index="973" dependencies=""/>
      <Unknown index="974" dependencies=""/>
      <Unknown index="975" dependencies=""/>
      <Unknown index="976" dependencies=""/>
      <Unknown index="977" dependencies=""/>
      <Unknown index="978" dependencies=""/>
      <Unknown index="979" dependencies=""/>
      <Unknown index="980" dependencies=""/>
      <Unknown index="981" dependencies=""/>
      <Unknown index="982" dependencies=""/>
      <Unknown index="983" dependencies=""/>
      <Unknown index="984" dependencies=""/>
      <Unknown index="985" dependencies=""/>
      <Unknown index="986" dependencies=""/>
      <Unknown index="987" dependencies=""/>
      <Unknown index="988" dependencies=""/>
      <Unknown index="989" dependencies=""/>
      <Unknown index="990" dependencies=""/>
      <Unknown index="991" dependencies=""/>
      <Unknown index="992" dependencies=""/>
      <Unknown index="993" dependencies=""/>
      <Unknown index="994" dependencies=""/>
      <Unknown index="995" dependencies=""/>
      <Unknown index="996" dependencies=""/>
      <Unknown index="997" dependencies=""/>
      <Unknown index="998" dependencies=""/>
      <Unknown index="999" dependencies=""/>
      <Unknown index="1000" dependencies=""/>
      <Unknown index="1001" dependencies=""/>
      <Unknown index="1002" dependencies=""/>
      <Unknown index="1003" dependencies=""/>
      <Unknown index="1004" dependencies=""/>
      <Unknown index="1005" dependencies=""/>
      <Unknown index="1006" dependencies=""/>
      <Unknown index="1007" dependencies=""/>
      <Unknown index="1008" dependencies=""/>
      <Unknown index="1009" dependencies=""/>
      <Unknown index="1010" dependencies=""/>
      <Unknown index="1011" dependencies=""/>
      <Unknown index="1012" dependencies=""/>
      <Unknown index="1013" dependencies=""/>
      <Unknown index="1014" dependencies=""/>
      <Unknown index="1015" dependencies=""/>
      <Unknown index="1016" dependencies=""/>
      <Unknown index="1017" dependencies=""/>
      <Unknown index="1018" dependencies=""/>
      <Unknown index="1019" dependencies=""/>
      <Unknown index="1020" dependencies=""/>
      <Unknown index="1021" dependencies=""/>
      <Unknown index="1022" dependencies=""/>
      <Unknown index="1023" dependencies=""/>
      <Unknown index="1024" dependencies=""/>
      <Unknown index="1025" dependencies=""/>
      <Unknown index="1026" dependencies=""/>
      <Unknown index="1027" dependencies=""/>
      <Unknown index="1028" dependencies=""/>
      <Unknown index="1029" dependencies=""/>
      <Unknown index="1030" dependencies=""/>
      <Unknown index="1031" dependencies=""/>
      <Unknown index="1032" dependencies=""/>
      <Unknown index="1033" dependencies=""/>
      <Unknown index="1034" dependencies=""/>
      <Unknown index="1035" dependencies=""/>
      <Unknown index="1036" dependencies=""/>
      <Unknown index="1037" dependencies=""/>
      <Unknown index="1038" dependencies=""/>
      <Unknown index="1039" dependencies=""/>
      <Unknown index="1040" dependencies=""/>
      <Unknown index="1041" dependencies=""/>
      <Unknown index="1042" dependencies=""/>
      <Unknown index="1043" dependencies=""/>
      <Unknown index="1044" dependencies=""/>
      <Unknown index="1045" dependencies=""/>
      <Unknown index="1046" dependencies=""/>
      <Unknown index="1047" dependencies=""/>
      <Unknown index="1048" dependencies=""/>
      <Unknown index="1049" dependencies=""/>
      <Unknown index="1050" dependencies=""/>
      <Unknown index="1051" dependencies=""/>
      <Unknown index="1052" dependencies=""/>
      <Unknown index="1053" dependencies=""/>
      <Unknown index="1054" dependencies=""/>
      <Unknown index="1055" dependencies=""/>
      <Unknown index="1056" dependencies=""/>
      <Unknown index="1057" dependencies=""/>
      <Unknown index="1058" dependencies=""/>
      <Unknown index="1059" dependencies=""/>
      <Unknown index="1060" dependencies=""/>
      <Unknown index="1061" dependencies=""/>
      <Unknown index="1062" dependencies=""/>
      <Unknown index="1063" dependencies=""/>
      <Unknown index="1064" dependencies=""/>
      <Unknown index="1065" dependencies=""/>
      <Unknown index="1066" dependencies=""/>
      <Unknown index="1067" dependencies=""/>
      <Unknown index="1068" dependencies=""/>
      <Unknown index="1069" dependencies=""/>
      <Unknown index="1070" dependencies=""/>
      <Unknown index="1071" dependencies=""/>
      <Unknown index="1072" dependencies=""/>
      <Unknown index="1073" dependencies=""/>
      <Unknown index="1074" dependencies=""/>
      <Unknown index="1075" dependencies=""/>
      <Unknown index="1076" dependencies=""/>
      <Unknown index="1077" dependencies=""/>
      <Unknown index="1078" dependencies=""/>
      <Unknown index="1079" dependencies=""/>
      <Unknown index="1080" dependencies=""/>
      <Unknown index="1081" dependencies=""/>
      <Unknown index="1082" dependencies=""/>
      <Unknown index="1083" dependencies=""/>
      <Unknown index="1084" dependencies=""/>
      <Unknown index="1085" dependencies=""/>
      <Unknown index="1086" dependencies=""/>
      <Unknown index="1087" dependencies=""/>
      <Unknown index="1088" dependencies=""/>
      <Unknown index="1089" dependencies=""/>
      <Unknown index="1090" dependencies=""/>
      <Unknown index="1091" dependencies=""/>
      <Unknown index="1092" dependencies=""/>
      <Unknown index="1093" dependencies=""/>
      <Unknown index="1094" dependencies=""/>
      <Unknown index="1095" dependencies=""/>
      <Unknown index="1096" dependencies=""/>
      <Unknown index="1097" dependencies=""/>
      <Unknown index="1098" dependencies=""/>
      <Unknown index="1099" dependencies=""/>
      <Unknown index="1100" dependencies=""/>
      <Unknown index="1101" dependencies=""/>
      <Unknown index="1102" dependencies=""/>
      <Unknown index="1103" dependencies=""/>
      <Unknown index="1104" dependencies=""/>
      <Unknown index="1105" dependencies=""/>
      <Unknown index="1106" dependencies=""/>
      <Unknown index="1107" dependencies=""/>
      <Unknown index="1108" dependencies=""/>
      <Unknown index="1109" dependencies=""/>
      <Unknown index="1110" dependencies=""/>
      <Unknown index="1111" dependencies=""/>
      <Unknown index="1112" dependencies=""/>
      <Unknown index="1113" dependencies=""/>
      <Unknown index="1114" dependencies=""/>
      <Unknown index="1115" dependencies=""/>
      <Unknown index="1116" dependencies=""/>
      <Unknown index="1117" dependencies=""/>
      <Unknown index="1118" dependencies=""/>
      <Unknown index="1119" dependencies=""/>
      <Unknown index="1120" dependencies=""/>
      <Unknown index="1121" dependencies=""/>
      <Unknown index="1122" dependencies=""/>
      <Unknown index="1123" dependencies=""/>
      <Unknown index="1124" dependencies=""/>
      <Unknown index="1125" dependencies=""/>
      <Unknown index="1126" dependencies=""/>
      <Unknown index="1127" dependencies=""/>
      <Unknown index="1128" dependencies=""/>
      <Unknown index="1129" dependencies=""/>
      <Unknown index="1130" dependencies=""/>
      <Unknown index="1131" dependencies=""/>
      <Unknown index="1132" dependencies=""/>
      <Unknown index="1133" dependencies=""/>
      <Unknown index="1134" dependencies=""/>
      <Unknown index="1135" dependencies=""/>
      <Unknown index="1136" dependencies=""/>
      <Unknown index="1137" dependencies=""/>
      <Unknown index="1138" dependencies=""/>
      <Unknown index="1139" dependencies=""/>
      <Unknown index="1140" dependencies=""/>
      <Unknown index="1141" dependencies=""/>
      <Unknown index="1142" dependencies=""/>
      <Unknown index="1143" dependencies=""/>
      <Unknown index="1144" dependencies=""/>
      <Unknown index="1145" dependencies=""/>
      <Unknown index="1146" dependencies=""/>
      <Unknown index="1147" dependencies=""/>
      <Unknown index="1148" dependencies=""/>
      <Unknown index="1149" dependencies=""/>
      <Unknown index="1150" dependencies=""/>
      <Unknown index="1151" dependencies=""/>
      <Unknown index="1152" dependencies=""/>
      <Unknown index="1153" dependencies=""/>
      <Unknown index="1154" dependencies=""/>
      <Unknown index="1155" dependencies=""/>
      <Unknown index="1156" dependencies=""/>
      <Unknown index="1157" dependencies=""/>
      <Unknown index="1158" dependencies=""/>
      <Unknown index="1159" dependencies=""/>
      <Unknown index="1160" dependencies=""/>
      <Unknown index="1161" dependencies=""/>
      <Unknown index="1162" dependencies=""/>
      <Unknown index="1163" dependencies=""/>
      <Unknown index="1164" dependencies=""/>
      <Unknown index="1165" dependencies=""/>
      <Unknown index="1166" dependencies=""/>
      <Unknown index="1167" dependencies=""/>
      <Unknown index="1168" dependencies=""/>
      <Unknown index="1169" dependencies=""/>
      <Unknown index="1170" dependencies=""/>
      <Unknown index="1171" dependencies=""/>
      <Unknown index="1172" dependencies=""/>
      <Unknown index="1173" dependencies=""/>
      <Unknown index="1174" dependencies=""/>
      <Unknown index="1175" dependencies=""/>
      <Unknown index="1176" dependencies=""/>
      <Unknown index="1177" dependencies=""/>
      <Unknown index="1178" dependencies=""/>
      <Unknown index="1179" dependencies=""/>
      <Unknown index="1180" dependencies=""/>
      <Unknown index="1181" dependencies=""/>
      <Unknown index="1182" dependencies=""/>
      <Unknown index="1183" dependencies=""/>
      <Unknown index="1184" dependencies=""/>
      <Unknown index="1185" dependencies=""/>
      <Unknown index="1186" dependencies=""/>
      <Unknown index="1187" dependencies=""/>
      <Unknown index="1188" dependencies=""/>
      <Unknown index="1189" dependencies=""/>
      <Unknown index="1190" dependencies=""/>
      <Unknown index="1191" dependencies=""/>
      <Unknown index="1192" dependencies=""/>
      <Unknown index="1193" dependencies=""/>
      <Unknown index="1194" dependencies=""/>
      <Unknown index="1195" dependencies=""/>
      <Unknown index="1196" dependencies=""/>
      <Unknown index="1197" dependencies=""/>
      <Unknown index="1198" dependencies=""/>
      <Unknown index="1199" dependencies=""/>
      <Unknown index="1200" dependencies=""/>
      <Unknown index="1201" dependencies=""/>
      <Unknown index="1202" dependencies=""/>
      <Unknown index="1203" dependencies=""/>
      <Unknown index="1204" dependencies=""/>
      <Unknown index="1205" dependencies=""/>
      <Unknown index="1206" dependencies=""/>
      <Unknown index="1207" dependencies=""/>
      <Unknown index="1208" dependencies=""/>
      <Unknown index="1209" dependencies=""/>
      <Unknown index="1210" dependencies=""/>
      <Unknown index="1211" dependencies=""/>
      <Unknown index="1212" dependencies=""/>
      <Unknown index="1213" dependencies=""/>
      <Unknown index="1214" dependencies=""/>
      <Unknown index="1215" dependencies=""/>
      <Unknown index="1216" dependencies=""/>
      <Unknown index="1217" dependencies=""/>
      <Unknown index="1218" dependencies=""/>
      <Unknown index="1219" dependencies=""/>
      <Unknown index="1220" dependencies=""/>
      <Unknown index="1221" dependencies=""/>
      <Unknown index="1222" dependencies=""/>
      <Unknown index="1223" dependencies=""/>
      <Unknown index="1224" dependencies=""/>
      <Unknown index="1225" dependencies=""/>
      <Unknown index="1226" dependencies=""/>
      <Unknown index="1227" dependencies=""/>
      <Unknown index="1228" dependencies=""/>
      <Unknown index="1229" dependencies=""/>
      <Unknown index="1230" dependencies=""/>
      <Unknown index="1231" dependencies=""/>
      <Unknown index="1232" dependencies=""/>
      <Unknown index="1233" dependencies=""/>
      <Unknown index="1234" dependencies=""/>
      <Unknown index="1235" dependencies=""/>
      <Unknown index="1236" dependencies=""/>
      <Unknown index="1237" dependencies=""/>
      <Unknown index="1238" dependencies=""/>
      <Unknown index="1239" dependencies=""/>
      <Unknown index="1240" dependencies=""/>
      <Unknown index="1241" dependencies=""/>
      <Unknown index="1242" dependencies=""/>
      <Unknown index="1243" dependencies=""/>
      <Unknown index="1244" dependencies=""/>
      <Unknown index="1245" dependencies=""/>
      <Unknown index="1246" dependencies=""/>
      <Unknown index="1247" dependencies=""/>
      <Unknown index="1248" dependencies=""/>
      <Unknown index="1249" dependencies=""/>
      <Unknown index="1250" dependencies=""/>
      <Unknown index="1251" dependencies=""/>
      <Unknown index="1252" dependencies=""/>
      <Unknown index="1253" dependencies=""/>
      <Unknown index="1254" dependencies=""/>
      <Unknown index="1255" dependencies=""/>
      <Unknown index="1256" dependencies=""/>
      <Unknown index="1257" dependencies=""/>
      <Unknown index="1258" dependencies=""/>
      <Unknown index="1259" dependencies=""/>
      <Unknown index="1260" dependencies=""/>
      <Unknown index="1261" dependencies=""/>
      <Unknown index="1262" dependencies=""/>
      <Unknown index="1263" dependencies=""/>
      <Unknown index="1264" dependencies=""/>
      <Unknown index="1265" dependencies=""/>
      <Unknown index="1266" dependencies=""/>
      <Unknown index="1267" dependencies=""/>
      <Unknown index="1268" dependencies=""/>
      <Unknown index="1269" dependencies=""/>
      <Unknown index="1270" dependencies=""/>
      <Unknown index="1271" dependencies=""/>
      <Unknown index="1272" dependencies=""/>
      <Unknown index="1273" dependencies=""/>
      <Unknown index="1274" dependencies=""/>
      <Unknown index="1275" dependencies=""/>
      <Unknown index="1276" dependencies=""/>
      <Unknown index="1277" dependencies=""/>
      <Unknown index="1278" dependencies=""/>
      <Unknown index="1279" dependencies=""/>
      <Unknown index="1280" dependencies=""/>
      <Unknown index="1281" dependencies=""/>
      <Unknown index="1282" dependencies=""/>
      <Unknown index="1283" dependencies=""/>
      <Unknown index="1284" dependencies=""/>
      <Unknown index="1285" dependencies=""/>
      <Unknown index="1286" dependencies=""/>
      <Unknown index="1287" dependencies=""/>
      <Unknown index="1288" dependencies=""/>
      <Unknown index="1289" dependencies=""/>
      <Unknown index="1290" dependencies=""/>
      <Unknown index="1291" dependencies=""/>
      <Unknown index="1292" dependencies=""/>
      <Unknown index="1293" dependencies=""/>
      <Unknown index="1294" dependencies=""/>
      <Unknown index="1295" dependencies=""/>
      <Unknown index="1296" dependencies=""/>
      <Unknown index="1297" dependencies=""/>
      <Unknown index="1298" dependencies=""/>
      <Unknown index="1299" dependencies=""/>
      <Unknown index="1300" dependencies=""/>
      <Unknown index="1301" dependencies=""/>
      <Unknown index="1302" dependencies=""/>
      <Unknown index="1303" dependencies=""/>
      <Unknown index="1304" dependencies=""/>
      <Unknown index="1305" dependencies=""/>
      <Unknown index="1306" dependencies=""/>
      <Unknown index="1307" dependencies=""/>
      <Unknown index="1308" dependencies=""/>
      <Unknown index="1309" dependencies=""/>
      <Unknown index="1310" dependencies=""/>
      <Unknown index="1311" dependencies=""/>
      <Unknown index="1312" dependencies=""/>
      <Unknown index="1313" dependencies=""/>
      <Unknown index="1314" dependencies=""/>
      <Unknown index="1315" dependencies=""/>
      <Unknown index="1316" dependencies=""/>
      <Unknown index="1317" dependencies=""/>
      <Unknown index="1318" dependencies=""/>
      <Unknown index="1319" dependencies=""/>
      <Unknown index="1320" dependencies=""/>
      <Unknown index="1321" dependencies=""/>
      <Unknown index="1322" dependencies=""/>
      <Unknown index="1323" dependencies=""/>
      <Unknown index="1324" dependencies=""/>
      <Unknown index="1325" dependencies=""/>
      <Unknown index="1326" dependencies=""/>
      <Unknown index="1327" dependencies=""/>
      <Unknown index="1328" dependencies=""/>
      <Unknown index="1329" dependencies=""/>
      <Unknown index="1330" dependencies=""/>
      <Unknown index="1331" dependencies=""/>
      <Unknown index="1332" dependencies=""/>
      <Unknown index="1333" dependencies=""/>
      <Unknown index="1334" dependencies=""/>
      <Unknown index="1335" dependencies=""/>
      <Unknown index="1336" dependencies=""/>
      <Unknown index="1337" dependencies=""/>
      <Unknown index="1338" dependencies=""/>
      <Unknown index="1339" dependencies=""/>
      <Unknown index="1340" dependencies=""/>
      <Unknown index="1341" dependencies=""/>
      <Unknown index="1342" dependencies=""/>
      <Unknown index="1343" dependencies=""/>
      <Unknown index="1344" dependencies=""/>
      <Unknown index="1345" dependencies=""/>
      <Unknown index="1346" dependencies=""/>
      <Unknown index="1347" dependencies=""/>
      <Unknown index="1348" dependencies=""/>
      <Unknown index="1349" dependencies=""/>
      <Unknown index="1350" dependencies=""/>
      <Unknown index="1351" dependencies=""/>
      <Unknown index="1352" dependencies=""/>
      <Unknown index="1353" dependencies=""/>
      <Unknown index="1354" dependencies=""/>
      <Unknown index="1355" dependencies=""/>
      <Unknown index="1356" dependencies=""/>
      <Unknown index="1357" dependencies=""/>
      <Unknown index="1358" dependencies=""/>
      <Unknown index="1359" dependencies=""/>
      <Unknown index="1360" dependencies=""/>
      <Unknown index="1361" dependencies=""/>
      <Unknown index="1362" dependencies=""/>
      <Unknown index="1363" dependencies=""/>
      <Unknown index="1364" dependencies=""/>
      <Unknown index="1365" dependencies=""/>
      <Unknown index="1366" dependencies=""/>
      <Unknown index="1367" dependencies=""/>
      <Unknown index="1368" dependencies=""/>
      <Unknown index="1369" dependencies=""/>
      <Unknown index="1370" dependencies=""/>
      <Unknown index="1371" dependencies=""/>
      <Unknown index="1372" dependencies=""/>
      <Unknown index="1373" dependencies=""/>
      <Unknown index="1374" dependencies=""/>
      <Unknown index="1375" dependencies=""/>
      <Unknown index="1376" dependencies=""/>
      <Unknown index="1377" dependencies=""/>
      <Unknown index="1378" dependencies=""/>
      <Unknown index="1379" dependencies=""/>
      <Unknown index="1380" dependencies=""/>
      <Unknown index="1381" dependencies=""/>
      <Unknown index="1382" dependencies=""/>
      <Unknown index="1383" dependencies=""/>
      <Unknown index="1384" dependencies=""/>
      <Unknown index="1385" dependencies=""/>
      <Unknown index="1386" dependencies=""/>
      <Unknown index="1387" dependencies=""/>
      <Unknown index="1388" dependencies=""/>
      <Unknown index="1389" dependencies=""/>
      <Unknown index="1390" dependencies=""/>
      <Unknown index="1391" dependencies=""/>
      <Unknown index="1392" dependencies=""/>
      <Unknown index="1393" dependencies=""/>
      <Unknown index="1394" dependencies=""/>
      <Unknown index="1395" dependencies=""/>
      <Unknown index="1396" dependencies=""/>
      <Unknown index="1397" dependencies=""/>
      <Unknown index="1398" dependencies=""/>
      <Unknown index="1399" dependencies=""/>
      <Unknown index="1400" dependencies=""/>
      <Unknown index="1401" dependencies=""/>
      <Unknown index="1402" dependencies=""/>
      <Unknown index="1403" dependencies=""/>
      <Unknown index="1404" dependencies=""/>
      <Unknown index="1405" dependencies=""/>
      <Unknown index="1406" dependencies=""/>
      <Unknown index="1407" dependencies=""/>
      <Unknown index="1408" dependencies=""/>
      <Unknown index="1409" dependencies=""/>
      <Unknown index="1410" dependencies=""/>
      <Unknown index="1411" dependencies=""/>
      <Unknown index="1412" dependencies=""/>
      <Unknown index="1413" dependencies=""/>
      <Unknown index="1414" dependencies=""/>
      <Unknown index="1415" dependencies=""/>
      <Unknown index="1416" dependencies=""/>
      <Unknown index="1417" dependencies=""/>
      <Unknown index="1418" dependencies=""/>
      <Unknown index="1419" dependencies=""/>
      <Unknown index="1420" dependencies=""/>
      <Unknown index="1421" dependencies=""/>
      <Unknown index="1422" dependencies=""/>
      <Unknown index="1423" dependencies=""/>
      <Unknown index="1424" dependencies=""/>
      <Unknown index="1425" dependencies=""/>
      <Unknown index="1426" dependencies=""/>
      <Unknown index="1427" dependencies=""/>
      <Unknown index="1428" dependencies=""/>
      <Unknown index="1429" dependencies=""/>
      <Unknown index="1430" dependencies=""/>
      <Unknown index="1431" dependencies=""/>
      <Unknown index="1432" dependencies=""/>
      <Unknown index="1433" dependencies=""/>
      <Unknown index="1434" dependencies=""/>
      <Unknown index="1435" dependencies=""/>
      <Unknown index="1436" dependencies=""/>
      <Unknown index="1437" dependencies=""/>
      <Unknown index="1438" dependencies=""/>
      <Unknown index="1439" dependencies=""/>
      <Unknown index="1440" dependencies=""/>
      <Unknown index="1441" dependencies=""/>
      <Unknown index="1442" dependencies=""/>
      <Unknown index="1443" dependencies=""/>
      <Unknown index="1444" dependencies=""/>
      <Unknown index="1445" dependencies=""/>
      <Unknown index="1446" dependencies=""/>
      <Unknown index="1447" dependencies=""/>
      <Unknown index="1448" dependencies=""/>
      <Unknown index="1449" dependencies=""/>
      <Unknown index="1450" dependencies=""/>
      <Unknown index="1451" dependencies=""/>
      <Unknown index="1452" dependencies=""/>
      <Unknown index="1453" dependencies=""/>
      <Unknown index="1454" dependencies=""/>
      <Unknown index="1455" dependencies=""/>
      <Unknown index="1456" dependencies=""/>
      <Unknown index="1457" dependencies=""/>
      <Unknown index="1458" dependencies=""/>
      <Unknown index="1459" dependencies=""/>
      <Unknown index="1460" dependencies=""/>
      <Unknown index="1461" dependencies=""/>
      <Unknown index="1462" dependencies=""/>
      <Unknown index="1463" dependencies=""/>
      <Unknown index="1464" dependencies=""/>
      <Unknown index="1465" dependencies=""/>
      <Unknown index="1466" dependencies=""/>
      <Unknown index="1467" dependencies=""/>
      <Unknown index="1468" dependencies=""/>
      <Unknown index="1469" dependencies=""/>
      <Unknown index="1470" dependencies=""/>
      <Unknown index="1471" dependencies=""/>
      <Unknown index="1472" dependencies=""/>
      <Unknown index="1473" dependencies=""/>
      <Unknown index="1474" dependencies=""/>
      <Unknown index="1475" dependencies=""/>
      <Unknown index="1476" dependencies=""/>
      <Unknown index="1477" dependencies=""/>
      <Unknown index="1478" dependencies=""/>
      <Unknown index="1479" dependencies=""/>
      <Unknown index="1480" dependencies=""/>
      <Unknown index="1481" dependencies=""/>
      <Unknown index="1482" dependencies=""/>
      <Unknown index="1483" dependencies=""/>
      <Unknown index="1484" dependencies=""/>
      <Unknown index="1485" dependencies=""/>
      <Unknown index="1486" dependencies=""/>
      <Unknown index="1487" dependencies=""/>
      <Unknown index="1488" dependencies=""/>
      <Unknown index="1489" dependencies=""/>
      <Unknown index="1490" dependencies=""/>
      <Unknown index="1491" dependencies=""/>
      <Unknown index="1492" dependencies=""/>
      <Unknown index="1493" dependencies=""/>
      <Unknown index="1494" dependencies=""/>
      <Unknown index="1495" dependencies=""/>
      <Unknown index="1496" dependencies=""/>
      <Unknown index="1497" dependencies=""/>
      <Unknown index="1498" dependencies=""/>
      <Unknown index="1499" dependencies=""/>
      <Unknown index="1500" dependencies=""/>
      <Unknown index="1501" dependencies=""/>
      <Unknown index="1502" dependencies=""/>
      <Unknown index="1503" dependencies=""/>
      <Unknown index="1504" dependencies=""/>
      <Unknown index="1505" dependencies=""/>
      <Unknown index="1506" dependencies=""/>
      <Unknown index="1507" dependencies=""/>
      <Unknown index="1508" dependencies=""/>
      <Unknown index="1509" dependencies=""/>
      <Unknown index="1510" dependencies=""/>
      <Unknown index="1511" dependencies=""/>
      <Unknown index="1512" dependencies=""/>
      <Unknown index="1513" dependencies=""/>
      <Unknown index="1514" dependencies=""/>
      <Unknown index="1515" dependencies=""/>
      <Unknown index="1516" dependencies=""/>
      <Unknown index="1517" dependencies=""/>
      <Unknown index="1518" dependencies=""/>
      <Unknown index="1519" dependencies=""/>
      <Unknown index="1520" dependencies=""/>
      <Unknown index="1521" dependencies=""/>
      <Unknown index="1522" dependencies=""/>
      <Unknown index="1523" dependencies=""/>
      <Unknown index="1524" dependencies=""/>
      <Unknown index="1525" dependencies=""/>
      <Unknown index="1526" dependencies=""/>
      <Unknown index="1527" dependencies=""/>
      <Unknown index="1528" dependencies=""/>
      <Unknown index="1529" dependencies=""/>
      <Unknown index="1530" dependencies=""/>
      <Unknown index="1531" dependencies=""/>
      <Unknown index="1532" dependencies=""/>
      <Unknown index="1533" dependencies=""/>
      <Unknown index="1534" dependencies=""/>
      <Unknown index="1535" dependencies=""/>
      <Unknown index="1536" dependencies=""/>
      <Unknown index="1537" dependencies=""/>
      <Unknown index="1538" dependencies=""/>
      <Unknown index="1539" dependencies=""/>
      <Unknown index="1540" dependencies=""/>
      <Unknown index="1541" dependencies=""/>
      <Unknown index="1542" dependencies=""/>
      <Unknown index="1543" dependencies=""/>
      <Unknown index="1544" dependencies=""/>
      <Unknown index="1545" dependencies=""/>
      <Unknown index="1546" dependencies=""/>
      <Unknown index="1547" dependencies=""/>
      <Unknown index="1548" dependencies=""/>
      <Unknown index="1549" dependencies=""/>
      <Unknown index="1550" dependencies=""/>
      <Unknown index="1551" dependencies=""/>
      <Unknown index="1552" dependencies=""/>
      <Unknown index="1553" dependencies=""/>
      <Unknown index="1554" dependencies=""/>
      <Unknown index="1555" dependencies=""/>
      <Unknown index="1556" dependencies=""/>
      <Unknown index="1557" dependencies=""/>
      <Unknown index="1558" dependencies=""/>
      <Unknown index="1559" dependencies=""/>
      <Unknown index="1560" dependencies=""/>
      <Unknown index="1561" dependencies=""/>
      <Unknown index="1562" dependencies=""/>
      <Unknown index="1563" dependencies=""/>
      <Unknown index="1564" dependencies=""/>
      <Unknown index="1565" dependencies=""/>
      <Unknown index="1566" dependencies=""/>
      <Unknown index="1567" dependencies=""/>
      <Unknown index="1568" dependencies=""/>
      <Unknown index="1569" dependencies=""/>
      <Unknown index="1570" dependencies=""/>
      <Unknown index="1571" dependencies=""/>
      <Unknown index="1572" dependencies=""/>
      <Unknown index="1573" dependencies=""/>
      <Unknown index="1574" dependencies=""/>
      <Unknown index="1575" dependencies=""/>
      <Unknown index="1576" dependencies=""/>
      <Unknown index="1577" dependencies=""/>
      <Unknown index="1578" dependencies=""/>
      <Unknown index="1579" dependencies=""/>
      <Unknown index="1580" dependencies=""/>
      <Unknown index="1581" dependencies=""/>
      <Unknown index="1582" dependencies=""/>
      <Unknown index="1583" dependencies=""/>
      <Unknown index="1584" dependencies=""/>
      <Unknown index="1585" dependencies=""/>
      <Unknown index="1586" dependencies=""/>
      <Unknown index="1587" dependencies=""/>
      <Unknown index="1588" dependencies=""/>
      <Unknown index="1589" dependencies=""/>
      <Unknown index="1590" dependencies=""/>
      <Unknown index="1591" dependencies=""/>
      <Unknown index="1592" dependencies=""/>
      <Unknown index="1593" dependencies=""/>
      <Unknown index="1594" dependencies=""/>
      <Unknown index="1595" dependencies=""/>
      <Unknown index="1596" dependencies=""/>
      <Unknown index="1597" dependencies=""/>
      <Unknown index="1598" dependencies=""/>
      <Unknown index="1599" dependencies=""/>
      <Unknown index="1600" dependencies=""/>
      <Unknown index="1601" dependencies=""/>
      <Unknown index="1602" dependencies=""/>
      <Unknown index="1603" dependencies=""/>
      <Unknown index="1604" dependencies=""/>
      <Unknown index="1605" dependencies=""/>
      <Unknown index="1606" dependencies=""/>
      <Unknown index="1607" dependencies=""/>
      <Unknown index="1608" dependencies=""/>
      <Unknown index="1609" dependencies=""/>
      <Unknown index="1610" dependencies=""/>
      <Unknown index="1611" dependencies=""/>
      <Unknown index="1612" dependencies=""/>
      <Unknown index="1613" dependencies=""/>
      <Unknown index="1614" dependencies=""/>
      <Unknown index="1615" dependencies=""/>
      <Unknown index="1616" dependencies=""/>
      <Unknown index="1617" dependencies=""/>
      <Unknown index="1618" dependencies=""/>
      <Unknown index="1619" dependencies=""/>
      <Unknown index="1620" dependencies=""/>
      <Unknown index="1621" dependencies=""/>
      <Unknown index="1622" dependencies=""/>
      <Unknown index="1623" dependencies=""/>
      <Unknown index="1624" dependencies=""/>
      <Unknown index="1625" dependencies=""/>
      <Unknown index="1626" dependencies=""/>
      <Unknown index="1627" dependencies=""/>
      <Unknown index="1628" dependencies=""/>
      <Unknown index="1629" dependencies=""/>
      <Unknown index="1630" dependencies=""/>
      <Unknown index="1631" dependencies=""/>
      <Unknown index="1632" dependencies=""/>
      <Unknown index="1633" dependencies=""/>
      <Unknown index="1634" dependencies=""/>
      <Unknown index="1635" dependencies=""/>
      <Unknown index="1636" dependencies=""/>
      <Unknown index="1637" dependencies=""/>
      <Unknown index="1638" dependencies=""/>
      <Unknown index="1639" dependencies=""/>
      <Unknown index="1640" dependencies=""/>
      <Unknown index="1641" dependencies=""/>
      <Unknown index="1642" dependencies=""/>
      <Unknown index="1643" dependencies=""/>
      <Unknown index="1644" dependencies=""/>
      <Unknown index="1645" dependencies=""/>
      <Unknown index="1646" dependencies=""/>
      <Unknown index="1647" dependencies=""/>
      <Unknown index="1648" dependencies=""/>
      <Unknown index="1649" dependencies=""/>
      <Unknown index="1650" dependencies=""/>
      <Unknown index="1651" dependencies=""/>
      <Unknown index="1652" dependencies=""/>
      <Unknown index="1653" dependencies=""/>
      <Unknown index="1654" dependencies=""/>
      <Unknown index="1655" dependencies=""/>
      <Unknown index="1656" dependencies=""/>
      <Unknown index="1657" dependencies=""/>
      <Unknown index="1658" dependencies=""/>
      <Unknown index="1659" dependencies=""/>
      <Unknown index="1660" dependencies=""/>
      <Unknown index="1661" dependencies=""/>
      <Unknown index="1662" dependencies=""/>
      <Unknown index="1663" dependencies=""/>
      <Unknown index="1664" dependencies=""/>
      <Unknown index="1665" dependencies=""/>
      <Unknown index="1666" dependencies=""/>
      <Unknown index="1667" dependencies=""/>
      <Unknown index="1668" dependencies=""/>
      <Unknown index="1669" dependencies=""/>
      <Unknown index="1670" dependencies=""/>
      <Unknown index="1671" dependencies=""/>
      <Unknown index="1672" dependencies=""/>
      <Unknown index="1673" dependencies=""/>
      <Unknown index="1674" dependencies=""/>
      <Unknown index="1675" dependencies=""/>
      <Unknown index="1676" dependencies=""/>
      <Unknown index="1677" dependencies=""/>
      <Unknown index="1678" dependencies=""/>
      <Unknown index="1679" dependencies=""/>
      <Unknown index="1680" dependencies=""/>
      <Unknown index="1681" dependencies=""/>
      <Unknown index="1682" dependencies=""/>
      <Unknown index="1683" dependencies=""/>
      <Unknown index="1684" dependencies=""/>
      <Unknown index="1685" dependencies=""/>
      <Unknown index="1686" dependencies=""/>
      <Unknown index="1687" dependencies=""/>
      <Unknown index="1688" dependencies=""/>
      <Unknown index="1689" dependencies=""/>
      <Unknown index="1690" dependencies=""/>
      <Unknown index="1691" dependencies=""/>
      <Unknown index="1692" dependencies=""/>
      <Unknown index="1693" dependencies=""/>
      <Unknown index="1694" dependencies=""/>
      <Unknown index="1695" dependencies=""/>
      <Unknown index="1696" dependencies=""/>
      <Unknown index="1697" dependencies=""/>
      <Unknown index="1698" dependencies=""/>
      <Unknown index="1699" dependencies=""/>
      <Unknown index="1700" dependencies=""/>
      <Unknown index="1701" dependencies=""/>
      <Unknown index="1702" dependencies=""/>
      <Unknown index="1703" dependencies=""/>
      <Unknown index="1704" dependencies=""/>
      <Unknown index="1705" dependencies=""/>
      <Unknown index="1706" dependencies=""/>
      <Unknown index="1707" dependencies=""/>
      <Unknown index="1708" dependencies=""/>
      <Unknown index="1709" dependencies=""/>
      <Unknown index="1710" dependencies=""/>
      <Unknown index="1711" dependencies=""/>
      <Unknown index="1712" dependencies=""/>
      <Unknown index="1713" dependencies=""/>
      <Unknown index="1714" dependencies=""/>
      <Unknown index="1715" dependencies=""/>
      <Unknown index="1716" dependencies=""/>
      <Unknown index="1717" dependencies=""/>
      <Unknown index="1718" dependencies=""/>
      <Unknown index="1719" dependencies=""/>
      <Unknown index="1720" dependencies=""/>
      <Unknown index="1721" dependencies=""/>
      <Unknown index="1722" dependencies=""/>
      <Unknown index="1723" dependencies=""/>
      <Unknown index="1724" dependencies=""/>
      <Unknown index="1725" dependencies=""/>
      <Unknown index="1726" dependencies=""/>
      <Unknown index="1727" dependencies=""/>
      <Unknown index="1728" dependencies=""/>
      <Unknown index="1729" dependencies=""/>
      <Unknown index="1730" dependencies=""/>
      <Unknown index="1731" dependencies=""/>
      <Unknown index="1732" dependencies=""/>
      <Unknown index="1733" dependencies=""/>
      <Unknown index="1734" dependencies=""/>
      <Unknown index="1735" dependencies=""/>
      <Unknown index="1736" dependencies=""/>
      <Unknown index="1737" dependencies=""/>
      <Unknown index="1738" dependencies=""/>
      <Unknown index="1739" dependencies=""/>
      <Unknown index="1740" dependencies=""/>
      <Unknown index="1741" dependencies=""/>
      <Unknown index="1742" dependencies=""/>
      <Unknown index="1743" dependencies=""/>
      <Unknown index="1744" dependencies=""/>
      <Unknown index="1745" dependencies=""/>
      <Unknown index="1746" dependencies=""/>
      <Unknown index="1747" dependencies=""/>
      <Unknown index="1748" dependencies=""/>
      <Unknown index="1749" dependencies=""/>
      <Unknown index="1750" dependencies=""/>
      <Unknown index="1751" dependencies=""/>
      <Unknown index="1752" dependencies=""/>
      <Unknown index="1753" dependencies=""/>
      <Unknown index="1754" dependencies=""/>
      <Unknown index="1755" dependencies=""/>
      <Unknown index="1756" dependencies=""/>
      <Unknown index="1757" dependencies=""/>
      <Unknown index="1758" dependencies=""/>
      <Unknown index="1759" dependencies=""/>
      <Unknown index="1760" dependencies=""/>
      <Unknown index="1761" dependencies=""/>
      <Unknown index="1762" dependencies=""/>
      <Unknown index="1763" dependencies=""/>
      <Unknown index="1764" dependencies=""/>
      <Unknown index="1765" dependencies=""/>
      <Unknown index="1766" dependencies=""/>
      <Unknown index="1767" dependencies=""/>
      <Unknown index="1768" dependencies=""/>
      <Unknown index="1769" dependencies=""/>
      <Unknown index="1770" dependencies=""/>
      <Unknown index="1771" dependencies=""/>
      <Unknown index="1772" dependencies=""/>
      <Unknown index="1773" dependencies=""/>
      <Unknown index="1774" dependencies=""/>
      <Unknown index="1775" dependencies=""/>
      <Unknown index="1776" dependencies=""/>
      <Unknown index="1777" dependencies=""/>
      <Unknown index="1778" dependencies=""/>
      <Unknown index="1779" dependencies=""/>
      <Unknown index="1780" dependencies=""/>
      <Unknown index="1781" dependencies=""/>
      <Unknown index="1782" dependencies=""/>
      <Unknown index="1783" dependencies=""/>
      <Unknown index="1784" dependencies=""/>
      <Unknown index="1785" dependencies=""/>
      <Unknown index="1786" dependencies=""/>
      <Unknown index="1787" dependencies=""/>
      <Unknown index="1788" dependencies=""/>
      <Unknown index="1789" dependencies=""/>
      <Unknown index="1790" dependencies=""/>
      <Unknown index="1791" dependencies=""/>
      <Unknown index="1792" dependencies=""/>
      <Unknown index="1793" dependencies=""/>
      <Unknown index="1794" dependencies=""/>
      <Unknown index="1795" dependencies=""/>
      <Unknown index="1796" dependencies=""/>
      <Unknown index="1797" dependencies=""/>
      <Unknown index="1798" dependencies=""/>
      <Unknown index="1799" dependencies=""/>
      <Unknown index="1800" dependencies=""/>
      <Unknown index="1801" dependencies=""/>
      <Unknown index="1802" dependencies=""/>
      <Unknown index="1803" dependencies=""/>
      <Unknown index="1804" dependencies=""/>
      <Unknown index="1805" dependencies=""/>
      <Unknown index="1806" dependencies=""/>
      <Unknown index="1807" dependencies=""/>
      <Unknown index="1808" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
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
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
      <Unknown index="1286"/>
      <Unknown index="1287"/>
      <Unknown index="1288"/>
      <Unknown index="1289"/>
      <Unknown index="1290"/>
      <Unknown index="1291"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1294"/>
      <Unknown index="1295"/>
      <Unknown index="1296"/>
      <Unknown index="1297"/>
      <Unknown index="1298"/>
      <Unknown index="1299"/>
      <Unknown index="1300"/>
      <Unknown index="1301"/>
      <Unknown index="1302"/>
      <Unknown index="1303"/>
      <Unknown index="1304"/>
      <Unknown index="1305"/>
      <Unknown index="1306"/>
      <Unknown index="1307"/>
      <Unknown index="1308"/>
      <Unknown index="1309"/>
      <Unknown index="1310"/>
      <Unknown index="1311"/>
      <Unknown index="1312"/>
      <Unknown index="1313"/>
      <Unknown index="1314"/>
      <Unknown index="1315"/>
      <Unknown index="1316"/>
      <Unknown index="1317"/>
      <Unknown index="1318"/>
      <Unknown index="1319"/>
      <Unknown index="1320"/>
      <Unknown index="1321"/>
      <Unknown index="1322"/>
      <Unknown index="1323"/>
      <Unknown index="1324"/>
      <Unknown index="1325"/>
      <Unknown index="1326"/>
      <Unknown index="1327"/>
      <Unknown index="1328"/>
      <Unknown index="1329"/>
      <Unknown index="1330"/>
      <Unknown index="1331"/>
      <Unknown index="1332"/>
      <Unknown index="1333"/>
      <Unknown index="1334"/>
      <Unknown index="1335"/>
      <Unknown index="1336"/>
      <Unknown index="1337"/>
      <Unknown index="1338"/>
      <Unknown index="1339"/>
      <Unknown index="1340"/>
      <Unknown index="1341"/>
      <Unknown index="1342"/>
      <Unknown index="1343"/>
      <Unknown index="1344"/>
      <Unknown index="1345"/>
      <Unknown index="1346"/>
      <Unknown index="1347"/>
      <Unknown index="1348"/>
      <Unknown index="1349"/>
      <Unknown index="1350"/>
      <Unknown index="1351"/>
      <Unknown index="1352"/>
      <Unknown index="1353"/>
      <Unknown index="1354"/>
      <Unknown index="1355"/>
      <Unknown index="1356"/>
      <Unknown index="1357"/>
      <Unknown index="1358"/>
      <Unknown index="1359"/>
      <Unknown index="1360"/>
      <Unknown index="1361"/>
      <Unknown index="1362"/>
      <Unknown index="1363"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1366"/>
      <Unknown index="1367"/>
      <Unknown index="1368"/>
      <Unknown index="1369"/>
      <Unknown index="1370"/>
      <Unknown index="1371"/>
      <Unknown index="1372"/>
      <Unknown index="1373"/>
      <Unknown index="1374"/>
      <Unknown index="1375"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1378"/>
      <Unknown index="1379"/>
      <Unknown index="1380"/>
      <Unknown index="1381"/>
      <Unknown index="1382"/>
      <Unknown index="1383"/>
      <Unknown index="1384"/>
      <Unknown index="1385"/>
      <Unknown index="1386"/>
      <Unknown index="1387"/>
      <Unknown index="1388"/>
      <Unknown index="1389"/>
      <Unknown index="1390"/>
      <Unknown index="1391"/>
      <Unknown index="1392"/>
      <Unknown index="1393"/>
      <Unknown index="1394"/>
      <Unknown index="1395"/>
      <Unknown index="1396"/>
      <Unknown index="1397"/>
      <Unknown index="1398"/>
      <Unknown index="1399"/>
      <Unknown index="1400"/>
      <Unknown index="1401"/>
      <Unknown index="1402"/>
      <Unknown index="1403"/>
      <Unknown index="1404"/>
      <Unknown index="1405"/>
      <Unknown index="1406"/>
      <Unknown index="1407"/>
      <Unknown index="1408"/>
      <Unknown index="1409"/>
      <Unknown index="1410"/>
      <Unknown index="1411"/>
      <Unknown index="1412"/>
      <Unknown index="1413"/>
      <Unknown index="1414"/>
      <Unknown index="1415"/>
      <Unknown index="1416"/>
      <Unknown index="1417"/>
      <Unknown index="1418"/>
      <Unknown index="1419"/>
      <Unknown index="1420"/>
      <Unknown index="1421"/>
      <Unknown index="1422"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1426"/>
      <Unknown index="1427"/>
      <Unknown index="1428"/>
      <Unknown index="1429"/>
      <Unknown index="1430"/>
      <Unknown index="1431"/>
      <Unknown index="1432"/>
      <Unknown index="1433"/>
      <Unknown index="1434"/>
      <Unknown index="1435"/>
      <Unknown index="1436"/>
      <Unknown index="1437"/>
      <Unknown index="1438"/>
      <Unknown index="1439"/>
      <Unknown index="1440"/>
      <Unknown index="1441"/>
      <Unknown index="1442"/>
      <Unknown index="1443"/>
      <Unknown index="1444"/>
      <Unknown index="1445"/>
      <Unknown index="1446"/>
      <Unknown index="1447"/>
      <Unknown index="1448"/>
      <Unknown index="1449"/>
      <Unknown index="1450"/>
      <Unknown index="1451"/>
      <Unknown index="1452"/>
      <Unknown index="1453"/>
      <Unknown index="1454"/>
      <Unknown index="1455"/>
      <Unknown index="1456"/>
      <Unknown index="1457"/>
      <Unknown index="1458"/>
      <Unknown index="1459"/>
      <Unknown index="1460"/>
      <Unknown index="1461"/>
      <Unknown index="1462"/>
      <Unknown index="1463"/>
      <Unknown index="1464"/>
      <Unknown index="1465"/>
      <Unknown index="1466"/>
      <Unknown index="1467"/>
      <Unknown index="1468"/>
      <Unknown index="1469"/>
      <Unknown index="1470"/>
      <Unknown index="1471"/>
      <Unknown index="1472"/>
      <Unknown index="1473"/>
      <Unknown index="1474"/>
      <Unknown index="1475"/>
      <Unknown index="1476"/>
      <Unknown index="1477"/>
      <Unknown index="1478"/>
      <Unknown index="1479"/>
      <Unknown index="1480"/>
      <Unknown index="1481"/>
      <Unknown index="1482"/>
      <Unknown index="1483"/>
      <Unknown index="1484"/>
      <Unknown index="1485"/>
      <Unknown index="1486"/>
      <Unknown index="1487"/>
      <Unknown index="1488"/>
      <Unknown index="1489"/>
      <Unknown index="1490"/>
      <Unknown index="1491"/>
      <Unknown index="1492"/>
      <Unknown index="1493"/>
      <Unknown index="1494"/>
      <Unknown index="1495"/>
      <Unknown index="1496"/>
      <Unknown index="1497"/>
      <Unknown index="1498"/>
      <Unknown index="1499"/>
      <Unknown index="1500"/>
      <Unknown index="1501"/>
      <Unknown index="1502"/>
      <Unknown index="1503"/>
      <Unknown index="1504"/>
      <Unknown index="1505"/>
      <Unknown index="1506"/>
      <Unknown index="1507"/>
      <Unknown index="1508"/>
      <Unknown index="1509"/>
      <Unknown index="1510"/>
      <Unknown index="1511"/>
      <Unknown index="1512"/>
      <Unknown index="1513"/>
      <Unknown index="1514"/>
      <Unknown index="1515"/>
      <Unknown index="1516"/>
      <Unknown index="1517"/>
      <Unknown index="1518"/>
      <Unknown index="1519"/>
      <Unknown index="1520"/>
      <Unknown index="1521"/>
      <Unknown index="1522"/>
      <Unknown index="1523"/>
      <Unknown index="1524"/>
      <Unknown index="1525"/>
      <Unknown index="1526"/>
      <Unknown index="1527"/>
      <Unknown index="1528"/>
      <Unknown index="1529"/>
      <Unknown index="1530"/>
      <Unknown index="1531"/>
      <Unknown index="1532"/>
      <Unknown index="1533"/>
      <Unknown index="1534"/>
      <Unknown index="1535"/>
      <Unknown index="1536"/>
      <Unknown index="1537"/>
      <Unknown index="1538"/>
      <Unknown index="1539"/>
      <Unknown index="1540"/>
      <Unknown index="1541"/>
      <Unknown index="1542"/>
      <Unknown index="1543"/>
      <Unknown index="1544"/>
      <Unknown index="1545"/>
      <Unknown index="1546"/>
      <Unknown index="1547"/>
      <Unknown index="1548"/>
      <Unknown index="1549"/>
      <Unknown index="1550"/>
      <Unknown index="1551"/>
      <Unknown index="1552"/>
      <Unknown index="1553"/>
      <Unknown index="1554"/>
      <Unknown index="1555"/>
      <Unknown index="1556"/>
      <Unknown index="1557"/>
      <Unknown index="1558"/>
      <Unknown index="1559"/>
      <Unknown index="1560"/>
      <Unknown index="1561"/>
      <Unknown index="1562"/>
      <Unknown index="1563"/>
      <Unknown index="1564"/>
      <Unknown index="1565"/>
      <Unknown index="1566"/>
      <Unknown index="1567"/>
      <Unknown index="1568"/>
      <Unknown index="1569"/>
      <Unknown index="1570"/>
      <Unknown index="1571"/>
      <Unknown index="1572"/>
      <Unknown index="1573"/>
      <Unknown index="1574"/>
      <Unknown index="1575"/>
      <Unknown index="1576"/>
      <Unknown index="1577"/>
      <Unknown index="1578"/>
      <Unknown index="1579"/>
      <Unknown index="1580"/>
      <Unknown index="1581"/>
      <Unknown index="1582"/>
      <Unknown index="1583"/>
      <Unknown index="1584"/>
      <Unknown index="1585"/>
      <Unknown index="1586"/>
      <Unknown index="1587"/>
      <Unknown index="1588"/>
      <Unknown index="1589"/>
      <Unknown index="1590"/>
      <Unknown index="1591"/>
      <Unknown index="1592"/>
      <Unknown index="1593"/>
      <Unknown index="1594"/>
      <Unknown index="1595"/>
      <Unknown index="1596"/>
      <Unknown index="1597"/>
      <Unknown index="1598"/>
      <Unknown index="1599"/>
      <Unknown index="1600"/>
      <Unknown index="1601"/>
      <Unknown index="1602"/>
      <Unknown index="1603"/>
      <Unknown index="1604"/>
      <Unknown index="1605"/>
      <Unknown index="1606"/>
      <Unknown index="1607"/>
      <Unknown index="1608"/>
      <Unknown index="1609"/>
      <Unknown index="1610"/>
      <Unknown index="1611"/>
      <Unknown index="1612"/>
      <Unknown index="1613"/>
      <Unknown index="1614"/>
      <Unknown index="1615"/>
      <Unknown index="1616"/>
      <Unknown index="1617"/>
      <Unknown index="1618"/>
      <Unknown index="1619"/>
      <Unknown index="1620"/>
      <Unknown index="1621"/>
      <Unknown index="1622"/>
      <Unknown index="1623"/>
      <Unknown index="1624"/>
      <Unknown index="1625"/>
      <Unknown index="1626"/>
      <Unknown index="1627"/>
      <Unknown index="1628"/>
      <Unknown index="1629"/>
      <Unknown index="1630"/>
      <Unknown index="1631"/>
      <Unknown index="1632"/>
      <Unknown index="1633"/>
      <Unknown index="1634"/>
      <Unknown index="1635"/>
      <Unknown index="1636"/>
      <Unknown index="1637"/>
      <Unknown index="1638"/>
      <Unknown index="1639"/>
      <Unknown index="1640"/>
      <Unknown index="1641"/>
      <Unknown index="1642"/>
      <Unknown index="1643"/>
      <Unknown index="1644"/>
      <Unknown index="1645"/>
      <Unknown index="1646"/>
      <Unknown index="1647"/>
      <Unknown index="1648"/>
      <Unknown index="1649"/>
      <Unknown index="1650"/>
      <Unknown index="1651"/>
      <Unknown index="1652"/>
      <Unknown index="1653"/>
      <Unknown index="1654"/>
      <Unknown index="1655"/>
      <Unknown index="1656"/>
      <Unknown index="1657"/>
      <Unknown index="1658"/>
      <Unknown index="1659"/>
      <Unknown index="1660"/>
      <Unknown index="1661"/>
      <Unknown index="1662"/>
      <Unknown index="1663"/>
      <Unknown index="1664"/>
      <Unknown index="1665"/>
      <Unknown index="1666"/>
      <Unknown index="1667"/>
      <Unknown index="1668"/>
      <Unknown index="1669"/>
      <Unknown index="1670"/>
      <Unknown index="1671"/>
      <Unknown index="1672"/>
      <Unknown index="1673"/>
      <Unknown index="1674"/>
      <Unknown index="1675"/>
      <Unknown index="1676"/>
      <Unknown index="1677"/>
      <Unknown index="1678"/>
      <Unknown index="1679"/>
      <Unknown index="1680"/>
      <Unknown index="1681"/>
      <Unknown index="1682"/>
      <Unknown index="1683"/>
      <Unknown index="1684"/>
      <Unknown index="1685"/>
      <Unknown index="1686"/>
      <Unknown index="1687"/>
      <Unknown index="1688"/>
      <Unknown index="1689"/>
      <Unknown index="1690"/>
      <Unknown index="1691"/>
      <Unknown index="1692"/>
      <Unknown index="1693"/>
      <Unknown index="1694"/>
      <Unknown index="1695"/>
      <Unknown index="1696"/>
      <Unknown index="1697"/>
      <Unknown index="1698"/>
      <Unknown index="1699"/>
      <Unknown index="1700"/>
      <Unknown index="1701"/>
      <Unknown index="1702"/>
      <Unknown index="1703"/>
      <Unknown index="1704"/>
      <Unknown index="1705"/>
      <Unknown index="1706"/>
      <Unknown index="1707"/>
      <Unknown index="1708"/>
      <Unknown index="1709"/>
      <Unknown index="1710"/>
      <Unknown index="1711"/>
      <Unknown index="1712"/>
      <Unknown index="1713"/>
      <Unknown index="1714"/>
      <Unknown index="1715"/>
      <Unknown index="1716"/>
      <Unknown index="1717"/>
      <Unknown index="1718"/>
      <Unknown index="1719"/>
      <Unknown index="1720"/>
      <Unknown index="1721"/>
      <Unknown index="1722"/>
      <Unknown index="1723"/>
      <Unknown index="1724"/>
      <Unknown index="1725"/>
      <Unknown index="1726"/>
      <Unknown index="1727"/>
      <Unknown index="1728"/>
      <Unknown index="1729"/>
      <Unknown index="1730"/>
      <Unknown index="1731"/>
      <Unknown index="1732"/>
      <Unknown index="1733"/>
      <Unknown index="1734"/>
      <Unknown index="1735"/>
      <Unknown index="1736"/>
      <Unknown index="1737"/>
      <Unknown index="1738"/>
      <Unknown index="1739"/>
      <Unknown index="1740"/>
      <Unknown index="1741"/>
      <Unknown index="1742"/>
      <Unknown index="1743"/>
      <Unknown index="1744"/>
      <Unknown index="1745"/>
      <Unknown index="1746"/>
      <Unknown index="1747"/>
      <Unknown index="1748"/>
      <Unknown index="1749"/>
      <Unknown index="1750"/>
      <Unknown index="1751"/>
      <Unknown index="1752"/>
      <Unknown index="1753"/>
      <Unknown index="1754"/>
      <Unknown index="1755"/>
      <Unknown index="1756"/>
      <Unknown index="1757"/>
      <Unknown index="1758"/>
      <Unknown index="1759"/>
      <Unknown index="1760"/>
      <Unknown index="1761"/>
      <Unknown index="1762"/>
      <Unknown index="1763"/>
      <Unknown index="1764"/>
      <Unknown index="1765"/>
      <Unknown index="1766"/>
      <Unknown index="1767"/>
      <Unknown index="1768"/>
      <Unknown index="1769"/>
      <Unknown index="1770"/>
      <Unknown index="1771"/>
      <Unknown index="1772"/>
      <Unknown index="1773"/>
      <Unknown index="1774"/>
      <Unknown index="1775"/>
      <Unknown index="1776"/>
      <Unknown index="1777"/>
      <Unknown index="1778"/>
      <Unknown index="1779"/>
      <Unknown index="1780"/>
      <Unknown index="1781"/>
      <Unknown index="1782"/>
      <Unknown index="1783"/>
      <Unknown index="1784"/>
      <Unknown index="1785"/>
      <Unknown index="1786"/>
      <Unknown index="1787"/>
      <Unknown index="1788"/>
      <Unknown index="1789"/>
      <Unknown index="1790"/>
      <Unknown index="1791"/>
      <Unknown index="1792"/>
      <Unknown index="1793"/>
      <Unknown index="1794"/>
      <Unknown index="1795"/>
      <Unknown index="1796"/>
      <Unknown index="1797"/>
      <Unknown index="1798"/>
      <Unknown index="1799"/>
      <Unknown index="1800"/>
      <Unknown index="1801"/>
      <Unknown index="1802"/>
      <Unknown index="1803"/>
      <Unknown index="1804"/>
      <Unknown index="1805"/>
      <Unknown index="1806"/>
      <Unknown index="1807"/>
      <Unknown index="1808"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
