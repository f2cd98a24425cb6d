<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bubble_fluid (rigid_wall)" guid="{b96de2b4-501a-1edd-974c-938b376a4c21}" description="Axisymmetric boundary-element bubble model; scene rigid_wall" generationTool="bubble-cosim 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="bubble_fluid" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.5" stepSize="0.01"/>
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
      <Real unit="1" start="0.4"/>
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
    <ScalarVariable name="p_g0" valueReference="6" description="initial gas pressure" causality="parameter" variability="fixed">
      <Real unit="1" start="1.5"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="gamma" valueReference="7" description="polytropic exponent" causality="parameter" variability="fixed">
      <Real unit="1" start="1.25"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="dphi_max" valueReference="8" description="step rule constant" causality="parameter" variability="fixed">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="dt_max" valueReference="9" description="largest step" causality="parameter" variability="fixed">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="dt_min_ratio" valueReference="10" description="dt_min = dt_max / dt_min_ratio" causality="parameter" variability="fixed">
      <Real unit="1" start="100000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="tolerance" valueReference="11" description="local error tolerance (integrators bogacki_shampine, dormand_prince)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0001"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="z_north" valueReference="1000" description="height of the bubble&apos;s north pole" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="z_south" valueReference="1001" description="height of the bubble&apos;s south pole" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="volume" valueReference="1002" description="bubble volume" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="p_gas" valueReference="1003" description="pressure in the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="speed_max" valueReference="1004" description="largest fluid speed on the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="r_eq" valueReference="1005" description="equivalent radius (3V/(4 pi))^(1/3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="dt_next" valueReference="1006" description="the model&apos;s next step by its step rule" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="collapse_height" valueReference="1007" description="height where the poles met (before the collapse: the mid-point of the poles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="collapse_time" valueReference="1008" description="time when the poles met (before the collapse: the current time)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="z_centroid" valueReference="1009" description="height of the bubble&apos;s centroid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="jet_direction" valueReference="1010" description="+1 jet upward, -1 downward, 0 none yet" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="end_state" valueReference="1011" description="how the bubble&apos;s run ended: 0 running or failed, 1 poles met, 2 minimum volume reached, 3 contact with the wall, 4 with the sphere, 5 with the structure" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="energy" valueReference="1012" description="total energy of bubble and fluid, KE + p_inf V + gas energy (- the hydrostatic work with gravity); conserved without a structure" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="collapse_extrapolated" valueReference="1013" description="time over which the collapse time and height were extrapolated from the last valid state (0 when measured)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="w_north" valueReference="1014" description="axial velocity of the north pole (positive up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="w_south" valueReference="1015" description="axial velocity of the south pole (positive up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="jet_speed" valueReference="1016" description="speed of the pole leading the collapse, max(-w_north, w_south, 0): at the last state before the poles meet, the jet speed at impact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="kelvin_impulse_z" valueReference="1017" description="axial Kelvin impulse of the bubble, rho * integral(phi n_z dS), n out of the fluid (into the bubble); positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="collapsed" valueReference="2000" description="the poles have met" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="r_b[1]" valueReference="300000" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="r_b[2]" valueReference="300001" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="r_b[3]" valueReference="300002" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="r_b[4]" valueReference="300003" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="r_b[5]" valueReference="300004" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="r_b[6]" valueReference="300005" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="r_b[7]" valueReference="300006" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="r_b[8]" valueReference="300007" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="r_b[9]" valueReference="300008" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="r_b[10]" valueReference="300009" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="r_b[11]" valueReference="300010" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="r_b[12]" valueReference="300011" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="r_b[13]" valueReference="300012" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="r_b[14]" valueReference="300013" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="r_b[15]" valueReference="300014" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="r_b[16]" valueReference="300015" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="r_b[17]" valueReference="300016" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="r_b[18]" valueReference="300017" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="r_b[19]" valueReference="300018" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="r_b[20]" valueReference="300019" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="r_b[21]" valueReference="300020" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="r_b[22]" valueReference="300021" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="r_b[23]" valueReference="300022" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="r_b[24]" valueReference="300023" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="r_b[25]" valueReference="300024" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="r_b[26]" valueReference="300025" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="r_b[27]" valueReference="300026" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="r_b[28]" valueReference="300027" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="r_b[29]" valueReference="300028" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="r_b[30]" valueReference="300029" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="r_b[31]" valueReference="300030" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="z_b[1]" valueReference="400000" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="z_b[2]" valueReference="400001" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="z_b[3]" valueReference="400002" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="z_b[4]" valueReference="400003" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="z_b[5]" valueReference="400004" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="z_b[6]" valueReference="400005" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="z_b[7]" valueReference="400006" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="z_b[8]" valueReference="400007" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="z_b[9]" valueReference="400008" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="z_b[10]" valueReference="400009" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="z_b[11]" valueReference="400010" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="z_b[12]" valueReference="400011" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="z_b[13]" valueReference="400012" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="z_b[14]" valueReference="400013" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="z_b[15]" valueReference="400014" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="z_b[16]" valueReference="400015" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="z_b[17]" valueReference="400016" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="z_b[18]" valueReference="400017" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="z_b[19]" valueReference="400018" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="z_b[20]" valueReference="400019" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="z_b[21]" valueReference="400020" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="z_b[22]" valueReference="400021" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="z_b[23]" valueReference="400022" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="z_b[24]" valueReference="400023" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="z_b[25]" valueReference="400024" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="z_b[26]" valueReference="400025" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="z_b[27]" valueReference="400026" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="z_b[28]" valueReference="400027" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="z_b[29]" valueReference="400028" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="z_b[30]" valueReference="400029" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="z_b[31]" valueReference="400030" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="phi_b[1]" valueReference="800000" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="phi_b[2]" valueReference="800001" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="phi_b[3]" valueReference="800002" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="phi_b[4]" valueReference="800003" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="phi_b[5]" valueReference="800004" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="phi_b[6]" valueReference="800005" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="phi_b[7]" valueReference="800006" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="phi_b[8]" valueReference="800007" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="phi_b[9]" valueReference="800008" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="phi_b[10]" valueReference="800009" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="phi_b[11]" valueReference="800010" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="phi_b[12]" valueReference="800011" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="phi_b[13]" valueReference="800012" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="phi_b[14]" valueReference="800013" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="phi_b[15]" valueReference="800014" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="phi_b[16]" valueReference="800015" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="phi_b[17]" valueReference="800016" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="phi_b[18]" valueReference="800017" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="phi_b[19]" valueReference="800018" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="phi_b[20]" valueReference="800019" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="phi_b[21]" valueReference="800020" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="phi_b[22]" valueReference="800021" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="phi_b[23]" valueReference="800022" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="phi_b[24]" valueReference="800023" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="phi_b[25]" valueReference="800024" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="phi_b[26]" valueReference="800025" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="phi_b[27]" valueReference="800026" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="phi_b[28]" valueReference="800027" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="phi_b[29]" valueReference="800028" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="phi_b[30]" valueReference="800029" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="phi_b[31]" valueReference="800030" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="vn_b[1]" valueReference="900000" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="vn_b[2]" valueReference="900001" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="vn_b[3]" valueReference="900002" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="vn_b[4]" valueReference="900003" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="vn_b[5]" valueReference="900004" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="vn_b[6]" valueReference="900005" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="vn_b[7]" valueReference="900006" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="vn_b[8]" valueReference="900007" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="vn_b[9]" valueReference="900008" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="vn_b[10]" valueReference="900009" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="vn_b[11]" valueReference="900010" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="vn_b[12]" valueReference="900011" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="vn_b[13]" valueReference="900012" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="vn_b[14]" valueReference="900013" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="vn_b[15]" valueReference="900014" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="vn_b[16]" valueReference="900015" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="vn_b[17]" valueReference="900016" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="vn_b[18]" valueReference="900017" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="vn_b[19]" valueReference="900018" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="vn_b[20]" valueReference="900019" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="vn_b[21]" valueReference="900020" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="vn_b[22]" valueReference="900021" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="vn_b[23]" valueReference="900022" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="vn_b[24]" valueReference="900023" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="vn_b[25]" valueReference="900024" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="vn_b[26]" valueReference="900025" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="vn_b[27]" valueReference="900026" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="vn_b[28]" valueReference="900027" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="vn_b[29]" valueReference="900028" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="vn_b[30]" valueReference="900029" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="vn_b[31]" valueReference="900030" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="speed_b[1]" valueReference="1000000" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="speed_b[2]" valueReference="1000001" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="speed_b[3]" valueReference="1000002" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="speed_b[4]" valueReference="1000003" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="speed_b[5]" valueReference="1000004" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="speed_b[6]" valueReference="1000005" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="speed_b[7]" valueReference="1000006" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="speed_b[8]" valueReference="1000007" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="speed_b[9]" valueReference="1000008" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="speed_b[10]" valueReference="1000009" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="speed_b[11]" valueReference="1000010" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="speed_b[12]" valueReference="1000011" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="speed_b[13]" valueReference="1000012" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="speed_b[14]" valueReference="1000013" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="speed_b[15]" valueReference="1000014" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="speed_b[16]" valueReference="1000015" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="speed_b[17]" valueReference="1000016" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="speed_b[18]" valueReference="1000017" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="speed_b[19]" valueReference="1000018" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="speed_b[20]" valueReference="1000019" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="speed_b[21]" valueReference="1000020" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="speed_b[22]" valueReference="1000021" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="speed_b[23]" valueReference="1000022" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="speed_b[24]" valueReference="1000023" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="speed_b[25]" valueReference="1000024" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="speed_b[26]" valueReference="1000025" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="speed_b[27]" valueReference="1000026" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="speed_b[28]" valueReference="1000027" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="speed_b[29]" valueReference="1000028" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="speed_b[30]" valueReference="1000029" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="speed_b[31]" valueReference="1000030" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="26" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
