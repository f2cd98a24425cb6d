<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bubble_membrane (membrane_dz)" guid="{2be88b5e-117a-77f7-fee6-27774ce54b7d}" description="Duncan &amp; Zhang spring-backed membrane (finite differences, Newmark): m w&apos;&apos; + K w - T (1/r)(r w&apos;)&apos; = -(p - p_inf); scene membrane_dz" generationTool="bubble-cosim 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="bubble_membrane" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="mass_per_area" valueReference="2" description="membrane mass per area m" causality="parameter" variability="fixed">
      <Real unit="1" start="2.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="stiffness_per_area" valueReference="3" description="spring constant per area K" causality="parameter" variability="fixed">
      <Real unit="1" start="2.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="tension" valueReference="4" description="membrane tension per length T" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0"/>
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
    <ScalarVariable name="vn[1]" valueReference="200000" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="vn[2]" valueReference="200001" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="vn[3]" valueReference="200002" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="vn[4]" valueReference="200003" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="vn[5]" valueReference="200004" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="vn[6]" valueReference="200005" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="vn[7]" valueReference="200006" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="vn[8]" valueReference="200007" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vn[9]" valueReference="200008" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="vn[10]" valueReference="200009" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="vn[11]" valueReference="200010" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="vn[12]" valueReference="200011" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="vn[13]" valueReference="200012" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="vn[14]" valueReference="200013" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="vn[15]" valueReference="200014" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="vn[16]" valueReference="200015" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="vn[17]" valueReference="200016" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="vn[18]" valueReference="200017" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="vn[19]" valueReference="200018" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="vn[20]" valueReference="200019" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="vn[21]" valueReference="200020" description="normal velocity, positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="un[1]" valueReference="300000" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="un[2]" valueReference="300001" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="un[3]" valueReference="300002" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="un[4]" valueReference="300003" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="un[5]" valueReference="300004" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="un[6]" valueReference="300005" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="un[7]" valueReference="300006" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="un[8]" valueReference="300007" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="un[9]" valueReference="300008" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="un[10]" valueReference="300009" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="un[11]" valueReference="300010" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="un[12]" valueReference="300011" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="un[13]" valueReference="300012" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="un[14]" valueReference="300013" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="un[15]" valueReference="300014" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="un[16]" valueReference="300015" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="un[17]" valueReference="300016" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="un[18]" valueReference="300017" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="un[19]" valueReference="300018" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="un[20]" valueReference="300019" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="un[21]" valueReference="300020" description="normal displacement (preload included), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="vn_north" valueReference="1000" description="normal velocity of interface node 1 (axis / north pole), positive into the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="un_north" valueReference="1001" description="normal displacement of interface node 1, preload included" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="vn_south" valueReference="1002" description="normal velocity of the last interface node (south pole / wall edge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="un_south" valueReference="1003" description="normal displacement of the last interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="strain_energy" valueReference="1004" description="strain energy of the whole body (2 pi x per radian)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="kinetic_energy" valueReference="1005" description="kinetic energy of the whole body" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="dt_next" valueReference="1006" description="always 0: the implicit Newmark integrator has no step preference" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="un_preload_north" valueReference="1007" description="static preload displacement of node 1 under p_inf" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="r_if[1]" valueReference="400000" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="r_if[2]" valueReference="400001" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="r_if[3]" valueReference="400002" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="r_if[4]" valueReference="400003" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="r_if[5]" valueReference="400004" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="r_if[6]" valueReference="400005" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="r_if[7]" valueReference="400006" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="r_if[8]" valueReference="400007" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="r_if[9]" valueReference="400008" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="r_if[10]" valueReference="400009" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="r_if[11]" valueReference="400010" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="r_if[12]" valueReference="400011" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="r_if[13]" valueReference="400012" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="r_if[14]" valueReference="400013" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="r_if[15]" valueReference="400014" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="r_if[16]" valueReference="400015" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="r_if[17]" valueReference="400016" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="r_if[18]" valueReference="400017" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="r_if[19]" valueReference="400018" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="r_if[20]" valueReference="400019" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="r_if[21]" valueReference="400020" description="radial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="z_if[1]" valueReference="500000" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="z_if[2]" valueReference="500001" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="z_if[3]" valueReference="500002" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="z_if[4]" valueReference="500003" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="z_if[5]" valueReference="500004" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="z_if[6]" valueReference="500005" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="z_if[7]" valueReference="500006" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="z_if[8]" valueReference="500007" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="z_if[9]" valueReference="500008" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="z_if[10]" valueReference="500009" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="z_if[11]" valueReference="500010" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="z_if[12]" valueReference="500011" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="z_if[13]" valueReference="500012" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="z_if[14]" valueReference="500013" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="z_if[15]" valueReference="500014" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="z_if[16]" valueReference="500015" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="z_if[17]" valueReference="500016" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="z_if[18]" valueReference="500017" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="z_if[19]" valueReference="500018" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="z_if[20]" valueReference="500019" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="z_if[21]" valueReference="500020" description="axial coordinate of the wetted node (undisturbed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="m_if[1]" valueReference="600000" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="m_if[2]" valueReference="600001" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="m_if[3]" valueReference="600002" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="m_if[4]" valueReference="600003" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="m_if[5]" valueReference="600004" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="m_if[6]" valueReference="600005" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="m_if[7]" valueReference="600006" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="m_if[8]" valueReference="600007" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="m_if[9]" valueReference="600008" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="m_if[10]" valueReference="600009" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="m_if[11]" valueReference="600010" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="m_if[12]" valueReference="600011" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="m_if[13]" valueReference="600012" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="m_if[14]" valueReference="600013" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="m_if[15]" valueReference="600014" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="m_if[16]" valueReference="600015" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="m_if[17]" valueReference="600016" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="m_if[18]" valueReference="600017" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="m_if[19]" valueReference="600018" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="m_if[20]" valueReference="600019" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="m_if[21]" valueReference="600020" description="mass per unit area behind the wetted node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="step_jacobian" valueReference="3000" description="true: fmi2GetDirectionalDerivative answers d vn[i] / d p[j] of the communication step just taken (the outputs after the step, the inputs held over it); false (the default, FMI 2.0): the derivative at one communication point, zero (an input acts only through the next step, so no output depends on an input)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
