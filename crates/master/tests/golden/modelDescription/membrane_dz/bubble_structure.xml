<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bubble_structure (membrane_dz)" guid="{12847825-327e-cb9e-4f9e-de6ed1418f33}" description="Axisymmetric linear-elastic finite elements (4-node quads, consistent mass, Newmark): M u&apos;&apos; + K u = R(p); scene membrane_dz" generationTool="bubble-cosim 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="backing.density" valueReference="2" description="density" causality="parameter" variability="fixed">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="backing.youngs_modulus" valueReference="3" description="Young&apos;s modulus" causality="parameter" variability="fixed">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="backing.poisson_ratio" valueReference="4" description="Poisson&apos;s ratio" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="membrane.density" valueReference="5" description="density" causality="parameter" variability="fixed">
      <Real unit="1" start="64.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="membrane.youngs_modulus" valueReference="6" description="Young&apos;s modulus" causality="parameter" variability="fixed">
      <Real unit="1" start="100.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="membrane.poisson_ratio" valueReference="7" description="Poisson&apos;s ratio" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0"/>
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
    <ScalarVariable name="vn[1]" valueReference="200000" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="vn[2]" valueReference="200001" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="vn[3]" valueReference="200002" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="vn[4]" valueReference="200003" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="vn[5]" valueReference="200004" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vn[6]" valueReference="200005" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="vn[7]" valueReference="200006" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="vn[8]" valueReference="200007" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="vn[9]" valueReference="200008" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="vn[10]" valueReference="200009" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="vn[11]" valueReference="200010" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="vn[12]" valueReference="200011" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="vn[13]" valueReference="200012" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="vn[14]" valueReference="200013" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="vn[15]" valueReference="200014" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="vn[16]" valueReference="200015" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="vn[17]" valueReference="200016" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="vn[18]" valueReference="200017" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="vn[19]" valueReference="200018" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="vn[20]" valueReference="200019" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="vn[21]" valueReference="200020" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="un[1]" valueReference="300000" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="un[2]" valueReference="300001" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="un[3]" valueReference="300002" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="un[4]" valueReference="300003" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="un[5]" valueReference="300004" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="un[6]" valueReference="300005" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="un[7]" valueReference="300006" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="un[8]" valueReference="300007" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="un[9]" valueReference="300008" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="un[10]" valueReference="300009" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="un[11]" valueReference="300010" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="un[12]" valueReference="300011" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="un[13]" valueReference="300012" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="un[14]" valueReference="300013" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="un[15]" valueReference="300014" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="un[16]" valueReference="300015" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="un[17]" valueReference="300016" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="un[18]" valueReference="300017" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="un[19]" valueReference="300018" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="un[20]" valueReference="300019" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="un[21]" valueReference="300020" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="vn_north" valueReference="1000" description="normal velocity of interface node 1 (axis / north pole), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="un_north" valueReference="1001" description="normal displacement of interface node 1, preload included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="vn_south" valueReference="1002" description="normal velocity of the last interface node (south pole / wall edge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="un_south" valueReference="1003" description="normal displacement of the last interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="strain_energy" valueReference="1004" description="strain energy of the whole body (2 pi x per radian)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="kinetic_energy" valueReference="1005" description="kinetic energy of the whole body" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="dt_next" valueReference="1006" description="always 0: the implicit Newmark integrator has no step preference" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="un_preload_north" valueReference="1007" description="static preload displacement of node 1 under p_inf" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="r_if[1]" valueReference="400000" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="r_if[2]" valueReference="400001" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="r_if[3]" valueReference="400002" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="r_if[4]" valueReference="400003" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="r_if[5]" valueReference="400004" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="r_if[6]" valueReference="400005" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="r_if[7]" valueReference="400006" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="r_if[8]" valueReference="400007" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="r_if[9]" valueReference="400008" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="r_if[10]" valueReference="400009" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="r_if[11]" valueReference="400010" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="r_if[12]" valueReference="400011" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="r_if[13]" valueReference="400012" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="r_if[14]" valueReference="400013" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="r_if[15]" valueReference="400014" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="r_if[16]" valueReference="400015" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="r_if[17]" valueReference="400016" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="r_if[18]" valueReference="400017" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="r_if[19]" valueReference="400018" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="r_if[20]" valueReference="400019" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="r_if[21]" valueReference="400020" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="z_if[1]" valueReference="500000" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="z_if[2]" valueReference="500001" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="z_if[3]" valueReference="500002" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="z_if[4]" valueReference="500003" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="z_if[5]" valueReference="500004" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="z_if[6]" valueReference="500005" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="z_if[7]" valueReference="500006" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="z_if[8]" valueReference="500007" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="z_if[9]" valueReference="500008" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="z_if[10]" valueReference="500009" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="z_if[11]" valueReference="500010" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="z_if[12]" valueReference="500011" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="z_if[13]" valueReference="500012" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="z_if[14]" valueReference="500013" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="z_if[15]" valueReference="500014" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="z_if[16]" valueReference="500015" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="z_if[17]" valueReference="500016" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="z_if[18]" valueReference="500017" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="z_if[19]" valueReference="500018" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="z_if[20]" valueReference="500019" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="z_if[21]" valueReference="500020" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="m_if[1]" valueReference="600000" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="m_if[2]" valueReference="600001" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="m_if[3]" valueReference="600002" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="m_if[4]" valueReference="600003" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="m_if[5]" valueReference="600004" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="m_if[6]" valueReference="600005" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="m_if[7]" valueReference="600006" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="m_if[8]" valueReference="600007" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="m_if[9]" valueReference="600008" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="m_if[10]" valueReference="600009" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="m_if[11]" valueReference="600010" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="m_if[12]" valueReference="600011" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="m_if[13]" valueReference="600012" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="m_if[14]" valueReference="600013" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="m_if[15]" valueReference="600014" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="m_if[16]" valueReference="600015" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="m_if[17]" valueReference="600016" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="m_if[18]" valueReference="600017" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="m_if[19]" valueReference="600018" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="m_if[20]" valueReference="600019" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="m_if[21]" valueReference="600020" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="von_mises[1]" valueReference="700000" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="von_mises[2]" valueReference="700001" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="von_mises[3]" valueReference="700002" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="von_mises[4]" valueReference="700003" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="von_mises[5]" valueReference="700004" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="von_mises[6]" valueReference="700005" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="von_mises[7]" valueReference="700006" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="von_mises[8]" valueReference="700007" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="von_mises[9]" valueReference="700008" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="von_mises[10]" valueReference="700009" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="von_mises[11]" valueReference="700010" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="von_mises[12]" valueReference="700011" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="von_mises[13]" valueReference="700012" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="von_mises[14]" valueReference="700013" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="von_mises[15]" valueReference="700014" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="von_mises[16]" valueReference="700015" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="von_mises[17]" valueReference="700016" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="von_mises[18]" valueReference="700017" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="von_mises[19]" valueReference="700018" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="von_mises[20]" valueReference="700019" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="von_mises[21]" valueReference="700020" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="von_mises[22]" valueReference="700021" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="von_mises[23]" valueReference="700022" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="von_mises[24]" valueReference="700023" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="von_mises[25]" valueReference="700024" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="von_mises[26]" valueReference="700025" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="von_mises[27]" valueReference="700026" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="von_mises[28]" valueReference="700027" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="von_mises[29]" valueReference="700028" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="von_mises[30]" valueReference="700029" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="von_mises[31]" valueReference="700030" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="von_mises[32]" valueReference="700031" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="von_mises[33]" valueReference="700032" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="von_mises[34]" valueReference="700033" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="von_mises[35]" valueReference="700034" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="von_mises[36]" valueReference="700035" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="von_mises[37]" valueReference="700036" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="von_mises[38]" valueReference="700037" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="von_mises[39]" valueReference="700038" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="von_mises[40]" valueReference="700039" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="von_mises[41]" valueReference="700040" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="von_mises[42]" valueReference="700041" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="von_mises[43]" valueReference="700042" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="von_mises[44]" valueReference="700043" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="von_mises[45]" valueReference="700044" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="von_mises[46]" valueReference="700045" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="von_mises[47]" valueReference="700046" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="von_mises[48]" valueReference="700047" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="von_mises[49]" valueReference="700048" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="von_mises[50]" valueReference="700049" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="von_mises[51]" valueReference="700050" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="von_mises[52]" valueReference="700051" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="von_mises[53]" valueReference="700052" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="von_mises[54]" valueReference="700053" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="von_mises[55]" valueReference="700054" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="von_mises[56]" valueReference="700055" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="von_mises[57]" valueReference="700056" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="von_mises[58]" valueReference="700057" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="von_mises[59]" valueReference="700058" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="von_mises[60]" valueReference="700059" description="von Mises stress at the element&apos;s centroid (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="u_r[1]" valueReference="800000" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="u_r[2]" valueReference="800001" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="u_r[3]" valueReference="800002" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="u_r[4]" valueReference="800003" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="u_r[5]" valueReference="800004" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="u_r[6]" valueReference="800005" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="u_r[7]" valueReference="800006" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="u_r[8]" valueReference="800007" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="u_r[9]" valueReference="800008" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="u_r[10]" valueReference="800009" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="u_r[11]" valueReference="800010" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="u_r[12]" valueReference="800011" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="u_r[13]" valueReference="800012" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="u_r[14]" valueReference="800013" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="u_r[15]" valueReference="800014" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="u_r[16]" valueReference="800015" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="u_r[17]" valueReference="800016" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="u_r[18]" valueReference="800017" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="u_r[19]" valueReference="800018" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="u_r[20]" valueReference="800019" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="u_r[21]" valueReference="800020" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="u_r[22]" valueReference="800021" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="u_r[23]" valueReference="800022" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="u_r[24]" valueReference="800023" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="u_r[25]" valueReference="800024" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="u_r[26]" valueReference="800025" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="u_r[27]" valueReference="800026" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="u_r[28]" valueReference="800027" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="u_r[29]" valueReference="800028" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="u_r[30]" valueReference="800029" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="u_r[31]" valueReference="800030" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="u_r[32]" valueReference="800031" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="u_r[33]" valueReference="800032" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="u_r[34]" valueReference="800033" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="u_r[35]" valueReference="800034" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="u_r[36]" valueReference="800035" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="u_r[37]" valueReference="800036" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="u_r[38]" valueReference="800037" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="u_r[39]" valueReference="800038" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="u_r[40]" valueReference="800039" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="u_r[41]" valueReference="800040" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="u_r[42]" valueReference="800041" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="u_r[43]" valueReference="800042" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="u_r[44]" valueReference="800043" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="u_r[45]" valueReference="800044" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="u_r[46]" valueReference="800045" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="u_r[47]" valueReference="800046" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="u_r[48]" valueReference="800047" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="u_r[49]" valueReference="800048" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="u_r[50]" valueReference="800049" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="u_r[51]" valueReference="800050" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="u_r[52]" valueReference="800051" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="u_r[53]" valueReference="800052" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="u_r[54]" valueReference="800053" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="u_r[55]" valueReference="800054" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="u_r[56]" valueReference="800055" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="u_r[57]" valueReference="800056" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="u_r[58]" valueReference="800057" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="u_r[59]" valueReference="800058" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="u_r[60]" valueReference="800059" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="u_r[61]" valueReference="800060" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="u_r[62]" valueReference="800061" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="u_r[63]" valueReference="800062" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="u_r[64]" valueReference="800063" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="u_r[65]" valueReference="800064" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="u_r[66]" valueReference="800065" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="u_r[67]" valueReference="800066" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="u_r[68]" valueReference="800067" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="u_r[69]" valueReference="800068" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="u_r[70]" valueReference="800069" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="u_r[71]" valueReference="800070" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="u_r[72]" valueReference="800071" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="u_r[73]" valueReference="800072" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="u_r[74]" valueReference="800073" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="u_r[75]" valueReference="800074" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="u_r[76]" valueReference="800075" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="u_r[77]" valueReference="800076" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="u_r[78]" valueReference="800077" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="u_r[79]" valueReference="800078" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="u_r[80]" valueReference="800079" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="u_r[81]" valueReference="800080" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="u_r[82]" valueReference="800081" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="u_r[83]" valueReference="800082" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="u_r[84]" valueReference="800083" description="radial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="u_z[1]" valueReference="900000" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="u_z[2]" valueReference="900001" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="u_z[3]" valueReference="900002" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="u_z[4]" valueReference="900003" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="u_z[5]" valueReference="900004" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="u_z[6]" valueReference="900005" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="u_z[7]" valueReference="900006" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="u_z[8]" valueReference="900007" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="u_z[9]" valueReference="900008" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="u_z[10]" valueReference="900009" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="u_z[11]" valueReference="900010" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="u_z[12]" valueReference="900011" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="u_z[13]" valueReference="900012" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="u_z[14]" valueReference="900013" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="u_z[15]" valueReference="900014" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="u_z[16]" valueReference="900015" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="u_z[17]" valueReference="900016" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="u_z[18]" valueReference="900017" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="u_z[19]" valueReference="900018" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="u_z[20]" valueReference="900019" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="u_z[21]" valueReference="900020" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="u_z[22]" valueReference="900021" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="u_z[23]" valueReference="900022" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="u_z[24]" valueReference="900023" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="u_z[25]" valueReference="900024" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="u_z[26]" valueReference="900025" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="u_z[27]" valueReference="900026" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="u_z[28]" valueReference="900027" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="u_z[29]" valueReference="900028" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="u_z[30]" valueReference="900029" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="u_z[31]" valueReference="900030" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="u_z[32]" valueReference="900031" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="u_z[33]" valueReference="900032" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="u_z[34]" valueReference="900033" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="u_z[35]" valueReference="900034" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="u_z[36]" valueReference="900035" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="u_z[37]" valueReference="900036" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="u_z[38]" valueReference="900037" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="u_z[39]" valueReference="900038" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="u_z[40]" valueReference="900039" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="u_z[41]" valueReference="900040" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="u_z[42]" valueReference="900041" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="u_z[43]" valueReference="900042" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="u_z[44]" valueReference="900043" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="u_z[45]" valueReference="900044" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="u_z[46]" valueReference="900045" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="u_z[47]" valueReference="900046" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="u_z[48]" valueReference="900047" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="u_z[49]" valueReference="900048" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="u_z[50]" valueReference="900049" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="u_z[51]" valueReference="900050" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="u_z[52]" valueReference="900051" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="u_z[53]" valueReference="900052" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="u_z[54]" valueReference="900053" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="u_z[55]" valueReference="900054" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="u_z[56]" valueReference="900055" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="u_z[57]" valueReference="900056" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="u_z[58]" valueReference="900057" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="u_z[59]" valueReference="900058" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="u_z[60]" valueReference="900059" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="u_z[61]" valueReference="900060" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="u_z[62]" valueReference="900061" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="u_z[63]" valueReference="900062" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="u_z[64]" valueReference="900063" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="u_z[65]" valueReference="900064" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="u_z[66]" valueReference="900065" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="u_z[67]" valueReference="900066" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="u_z[68]" valueReference="900067" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="u_z[69]" valueReference="900068" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="u_z[70]" valueReference="900069" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="u_z[71]" valueReference="900070" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="u_z[72]" valueReference="900071" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="u_z[73]" valueReference="900072" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="u_z[74]" valueReference="900073" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="u_z[75]" valueReference="900074" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="u_z[76]" valueReference="900075" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="u_z[77]" valueReference="900076" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="u_z[78]" valueReference="900077" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="u_z[79]" valueReference="900078" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="u_z[80]" valueReference="900079" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="u_z[81]" valueReference="900080" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="u_z[82]" valueReference="900081" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="u_z[83]" valueReference="900082" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="u_z[84]" valueReference="900083" description="axial displacement of the mesh node (preload included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="step_jacobian" valueReference="3000" description="true: fmi2GetDirectionalDerivative answers d vn[i] / d p[j] of the communication step just taken (the outputs after the step, the inputs held over it); false (the default, FMI 2.0): the derivative at one communication point, zero (an input acts only through the next step, so no output depends on an input)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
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
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
