<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bubble_fluid (membrane_dz)" guid="{dede7a20-8efb-6208-d006-808e3ee03efb}" description="Axisymmetric boundary-element bubble model; scene membrane_dz" generationTool="bubble-cosim 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="bubble_fluid" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors (always reported)"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Steps the model could not complete"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance is unusable"/>
    <Category name="logAll" description="Everything, including per-call tracing"/>
    <Category name="logFluid" description="Bubble model messages (sub-steps, collapse)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.5" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="rho" valueReference="1" description="fluid density" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="p_inf" valueReference="2" description="ambient pressure" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="r0" valueReference="3" description="initial bubble radius" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="z0" valueReference="4" description="initial height of the bubble centre" causality="parameter" variability="fixed">
      <Real unit="1" start="1.5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="r_max" valueReference="5" description="maximum radius (energy-integral start)" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="p_v" valueReference="6" description="vapour pressure" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="dphi_max" valueReference="7" description="step rule constant" causality="parameter" variability="fixed">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="dt_max" valueReference="8" description="largest step" causality="parameter" variability="fixed">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="dt_min_ratio" valueReference="9" description="dt_min = dt_max / dt_min_ratio" causality="parameter" variability="fixed">
      <Real unit="1" start="200.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tolerance" valueReference="10" description="local error tolerance (integrators bogacki_shampine, dormand_prince)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0001"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="m_if[1]" valueReference="700000" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="m_if[2]" valueReference="700001" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="m_if[3]" valueReference="700002" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="m_if[4]" valueReference="700003" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="m_if[5]" valueReference="700004" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="m_if[6]" valueReference="700005" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="m_if[7]" valueReference="700006" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="m_if[8]" valueReference="700007" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="m_if[9]" valueReference="700008" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="m_if[10]" valueReference="700009" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="m_if[11]" valueReference="700010" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="m_if[12]" valueReference="700011" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="m_if[13]" valueReference="700012" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="m_if[14]" valueReference="700013" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="m_if[15]" valueReference="700014" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="m_if[16]" valueReference="700015" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="m_if[17]" valueReference="700016" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="m_if[18]" valueReference="700017" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="m_if[19]" valueReference="700018" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="m_if[20]" valueReference="700019" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="m_if[21]" valueReference="700020" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="vn[1]" valueReference="100000" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="vn[2]" valueReference="100001" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="vn[3]" valueReference="100002" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vn[4]" valueReference="100003" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="vn[5]" valueReference="100004" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="vn[6]" valueReference="100005" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="vn[7]" valueReference="100006" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="vn[8]" valueReference="100007" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="vn[9]" valueReference="100008" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="vn[10]" valueReference="100009" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="vn[11]" valueReference="100010" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="vn[12]" valueReference="100011" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="vn[13]" valueReference="100012" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="vn[14]" valueReference="100013" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="vn[15]" valueReference="100014" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="vn[16]" valueReference="100015" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="vn[17]" valueReference="100016" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="vn[18]" valueReference="100017" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="vn[19]" valueReference="100018" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="vn[20]" valueReference="100019" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="vn[21]" valueReference="100020" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="p[1]" valueReference="200000" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="p[2]" valueReference="200001" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="p[3]" valueReference="200002" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="p[4]" valueReference="200003" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="p[5]" valueReference="200004" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="p[6]" valueReference="200005" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="p[7]" valueReference="200006" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="p[8]" valueReference="200007" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="p[9]" valueReference="200008" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="p[10]" valueReference="200009" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="p[11]" valueReference="200010" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="p[12]" valueReference="200011" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="p[13]" valueReference="200012" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="p[14]" valueReference="200013" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="p[15]" valueReference="200014" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="p[16]" valueReference="200015" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="p[17]" valueReference="200016" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="p[18]" valueReference="200017" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="p[19]" valueReference="200018" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="p[20]" valueReference="200019" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="p[21]" valueReference="200020" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="z_north" valueReference="1000" description="height of the bubble&apos;s north pole" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="z_south" valueReference="1001" description="height of the bubble&apos;s south pole" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="volume" valueReference="1002" description="bubble volume" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="p_gas" valueReference="1003" description="pressure in the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="speed_max" valueReference="1004" description="largest fluid speed on the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="r_eq" valueReference="1005" description="equivalent radius (3V/(4 pi))^(1/3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="dt_next" valueReference="1006" description="the model&apos;s next step by its step rule" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="collapse_height" valueReference="1007" description="height where the poles met (before the collapse: the mid-point of the poles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="collapse_time" valueReference="1008" description="time when the poles met (before the collapse: the current time)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="z_centroid" valueReference="1009" description="height of the bubble&apos;s centroid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="jet_direction" valueReference="1010" description="+1 jet upward, -1 downward, 0 none yet" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="end_state" valueReference="1011" description="how the bubble&apos;s run ended: 0 running or failed, 1 poles met, 2 minimum volume reached, 3 contact with the wall, 4 with the sphere, 5 with the structure" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="energy" valueReference="1012" description="total energy of bubble and fluid, KE + p_inf V + gas energy (- the hydrostatic work with gravity); conserved without a structure" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="collapse_extrapolated" valueReference="1013" description="time over which the collapse time and height were extrapolated from the last valid state (0 when measured)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="w_north" valueReference="1014" description="axial velocity of the north pole (positive up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="w_south" valueReference="1015" description="axial velocity of the south pole (positive up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="jet_speed" valueReference="1016" description="speed of the pole leading the collapse, max(-w_north, w_south, 0): at the last state before the poles meet, the jet speed at impact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="kelvin_impulse_z" valueReference="1017" description="axial Kelvin impulse of the bubble, rho * integral(phi n_z dS), n out of the fluid (into the bubble); positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="collapsed" valueReference="2000" description="the poles have met" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="r_b[1]" valueReference="300000" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="r_b[2]" valueReference="300001" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="r_b[3]" valueReference="300002" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="r_b[4]" valueReference="300003" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="r_b[5]" valueReference="300004" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="r_b[6]" valueReference="300005" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="r_b[7]" valueReference="300006" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="r_b[8]" valueReference="300007" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="r_b[9]" valueReference="300008" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="r_b[10]" valueReference="300009" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="r_b[11]" valueReference="300010" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="r_b[12]" valueReference="300011" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="r_b[13]" valueReference="300012" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="r_b[14]" valueReference="300013" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="r_b[15]" valueReference="300014" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="r_b[16]" valueReference="300015" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="r_b[17]" valueReference="300016" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="r_b[18]" valueReference="300017" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="r_b[19]" valueReference="300018" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="r_b[20]" valueReference="300019" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="r_b[21]" valueReference="300020" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="z_b[1]" valueReference="400000" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="z_b[2]" valueReference="400001" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="z_b[3]" valueReference="400002" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="z_b[4]" valueReference="400003" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="z_b[5]" valueReference="400004" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="z_b[6]" valueReference="400005" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="z_b[7]" valueReference="400006" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="z_b[8]" valueReference="400007" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="z_b[9]" valueReference="400008" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="z_b[10]" valueReference="400009" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="z_b[11]" valueReference="400010" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="z_b[12]" valueReference="400011" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="z_b[13]" valueReference="400012" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="z_b[14]" valueReference="400013" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="z_b[15]" valueReference="400014" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="z_b[16]" valueReference="400015" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="z_b[17]" valueReference="400016" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="z_b[18]" valueReference="400017" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="z_b[19]" valueReference="400018" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="z_b[20]" valueReference="400019" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="z_b[21]" valueReference="400020" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="r_if[1]" valueReference="500000" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="r_if[2]" valueReference="500001" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="r_if[3]" valueReference="500002" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="r_if[4]" valueReference="500003" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="r_if[5]" valueReference="500004" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="r_if[6]" valueReference="500005" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="r_if[7]" valueReference="500006" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="r_if[8]" valueReference="500007" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="r_if[9]" valueReference="500008" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="r_if[10]" valueReference="500009" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="r_if[11]" valueReference="500010" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="r_if[12]" valueReference="500011" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="r_if[13]" valueReference="500012" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="r_if[14]" valueReference="500013" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="r_if[15]" valueReference="500014" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="r_if[16]" valueReference="500015" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="r_if[17]" valueReference="500016" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="r_if[18]" valueReference="500017" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="r_if[19]" valueReference="500018" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="r_if[20]" valueReference="500019" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="r_if[21]" valueReference="500020" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="z_if[1]" valueReference="600000" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="z_if[2]" valueReference="600001" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="z_if[3]" valueReference="600002" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="z_if[4]" valueReference="600003" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="z_if[5]" valueReference="600004" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="z_if[6]" valueReference="600005" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="z_if[7]" valueReference="600006" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="z_if[8]" valueReference="600007" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="z_if[9]" valueReference="600008" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="z_if[10]" valueReference="600009" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="z_if[11]" valueReference="600010" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="z_if[12]" valueReference="600011" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="z_if[13]" valueReference="600012" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="z_if[14]" valueReference="600013" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="z_if[15]" valueReference="600014" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="z_if[16]" valueReference="600015" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="z_if[17]" valueReference="600016" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="z_if[18]" valueReference="600017" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="z_if[19]" valueReference="600018" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="z_if[20]" valueReference="600019" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="z_if[21]" valueReference="600020" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="phi_b[1]" valueReference="800000" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="phi_b[2]" valueReference="800001" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="phi_b[3]" valueReference="800002" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="phi_b[4]" valueReference="800003" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="phi_b[5]" valueReference="800004" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="phi_b[6]" valueReference="800005" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="phi_b[7]" valueReference="800006" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="phi_b[8]" valueReference="800007" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="phi_b[9]" valueReference="800008" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="phi_b[10]" valueReference="800009" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="phi_b[11]" valueReference="800010" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="phi_b[12]" valueReference="800011" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="phi_b[13]" valueReference="800012" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="phi_b[14]" valueReference="800013" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="phi_b[15]" valueReference="800014" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="phi_b[16]" valueReference="800015" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="phi_b[17]" valueReference="800016" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="phi_b[18]" valueReference="800017" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="phi_b[19]" valueReference="800018" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="phi_b[20]" valueReference="800019" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="phi_b[21]" valueReference="800020" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="vn_b[1]" valueReference="900000" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="vn_b[2]" valueReference="900001" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="vn_b[3]" valueReference="900002" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="vn_b[4]" valueReference="900003" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="vn_b[5]" valueReference="900004" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="vn_b[6]" valueReference="900005" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="vn_b[7]" valueReference="900006" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="vn_b[8]" valueReference="900007" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="vn_b[9]" valueReference="900008" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="vn_b[10]" valueReference="900009" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="vn_b[11]" valueReference="900010" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="vn_b[12]" valueReference="900011" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="vn_b[13]" valueReference="900012" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="vn_b[14]" valueReference="900013" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="vn_b[15]" valueReference="900014" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="vn_b[16]" valueReference="900015" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="vn_b[17]" valueReference="900016" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="vn_b[18]" valueReference="900017" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="vn_b[19]" valueReference="900018" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="vn_b[20]" valueReference="900019" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="vn_b[21]" valueReference="900020" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="speed_b[1]" valueReference="1000000" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="speed_b[2]" valueReference="1000001" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="speed_b[3]" valueReference="1000002" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="speed_b[4]" valueReference="1000003" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="speed_b[5]" valueReference="1000004" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="speed_b[6]" valueReference="1000005" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="speed_b[7]" valueReference="1000006" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="speed_b[8]" valueReference="1000007" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="speed_b[9]" valueReference="1000008" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="speed_b[10]" valueReference="1000009" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="speed_b[11]" valueReference="1000010" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="speed_b[12]" valueReference="1000011" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="speed_b[13]" valueReference="1000012" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="speed_b[14]" valueReference="1000013" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="speed_b[15]" valueReference="1000014" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="speed_b[16]" valueReference="1000015" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="speed_b[17]" valueReference="1000016" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="speed_b[18]" valueReference="1000017" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="speed_b[19]" valueReference="1000018" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="speed_b[20]" valueReference="1000019" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="speed_b[21]" valueReference="1000020" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="phi_if[1]" valueReference="1100000" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="phi_if[2]" valueReference="1100001" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="phi_if[3]" valueReference="1100002" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="phi_if[4]" valueReference="1100003" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="phi_if[5]" valueReference="1100004" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="phi_if[6]" valueReference="1100005" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="phi_if[7]" valueReference="1100006" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="phi_if[8]" valueReference="1100007" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="phi_if[9]" valueReference="1100008" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="phi_if[10]" valueReference="1100009" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="phi_if[11]" valueReference="1100010" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="phi_if[12]" valueReference="1100011" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="phi_if[13]" valueReference="1100012" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="phi_if[14]" valueReference="1100013" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="phi_if[15]" valueReference="1100014" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="phi_if[16]" valueReference="1100015" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="phi_if[17]" valueReference="1100016" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="phi_if[18]" valueReference="1100017" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="phi_if[19]" valueReference="1100018" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="phi_if[20]" valueReference="1100019" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="phi_if[21]" valueReference="1100020" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="speed_if[1]" valueReference="1200000" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="speed_if[2]" valueReference="1200001" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="speed_if[3]" valueReference="1200002" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="speed_if[4]" valueReference="1200003" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="speed_if[5]" valueReference="1200004" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="speed_if[6]" valueReference="1200005" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="speed_if[7]" valueReference="1200006" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="speed_if[8]" valueReference="1200007" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="speed_if[9]" valueReference="1200008" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="speed_if[10]" valueReference="1200009" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="speed_if[11]" valueReference="1200010" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="speed_if[12]" valueReference="1200011" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="speed_if[13]" valueReference="1200012" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="speed_if[14]" valueReference="1200013" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="speed_if[15]" valueReference="1200014" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="speed_if[16]" valueReference="1200015" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="speed_if[17]" valueReference="1200016" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="speed_if[18]" valueReference="1200017" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="speed_if[19]" valueReference="1200018" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="speed_if[20]" valueReference="1200019" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="speed_if[21]" valueReference="1200020" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="step_jacobian" valueReference="3000" description="true: fmi2GetDirectionalDerivative answers d p[i] / d vn[j] of the communication step just taken (the outputs after the step, the inputs held over it); false (the default, FMI 2.0): the derivative at one communication point, zero (an input acts only through the next step, so no output depends on an input)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
