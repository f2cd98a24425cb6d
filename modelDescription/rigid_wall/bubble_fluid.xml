<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bubble_fluid (rigid_wall)" guid="{6390b9c3-6c91-6317-979f-53b41bfb2161}" description="Axisymmetric boundary-element bubble model; scene rigid_wall" generationTool="bubble-cosim 0.1.0" version="0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="z_north" valueReference="1000" description="height of the bubble&apos;s north pole" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="z_south" valueReference="1001" description="height of the bubble&apos;s south pole" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="volume" valueReference="1002" description="bubble volume" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="p_gas" valueReference="1003" description="pressure in the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="speed_max" valueReference="1004" description="largest fluid speed on the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="r_eq" valueReference="1005" description="equivalent radius (3V/(4 pi))^(1/3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="dt_next" valueReference="1006" description="the model&apos;s next step by its step rule" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="collapse_height" valueReference="1007" description="height where the poles met (before the collapse: the mid-point of the poles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="collapse_time" valueReference="1008" description="time when the poles met (before the collapse: the current time)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="z_centroid" valueReference="1009" description="height of the bubble&apos;s centroid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="jet_direction" valueReference="1010" description="+1 jet upward, -1 downward, 0 none yet" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="end_state" valueReference="1011" description="how the bubble&apos;s run ended: 0 running or failed, 1 poles met, 2 minimum volume reached, 3 contact with the wall, 4 with the sphere, 5 with the structure" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="energy" valueReference="1012" description="total energy of bubble and fluid, KE + p_inf V + gas energy (- the hydrostatic work with gravity); conserved without a structure" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="collapse_extrapolated" valueReference="1013" description="time over which the collapse time and height were extrapolated from the last valid state (0 when measured)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="collapsed" valueReference="2000" description="the poles have met" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="r_b[1]" valueReference="300000" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="r_b[2]" valueReference="300001" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="r_b[3]" valueReference="300002" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="r_b[4]" valueReference="300003" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="r_b[5]" valueReference="300004" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="r_b[6]" valueReference="300005" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="r_b[7]" valueReference="300006" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="r_b[8]" valueReference="300007" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="r_b[9]" valueReference="300008" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="r_b[10]" valueReference="300009" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="r_b[11]" valueReference="300010" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="r_b[12]" valueReference="300011" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="r_b[13]" valueReference="300012" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="r_b[14]" valueReference="300013" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="r_b[15]" valueReference="300014" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="r_b[16]" valueReference="300015" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="r_b[17]" valueReference="300016" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="r_b[18]" valueReference="300017" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="r_b[19]" valueReference="300018" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="r_b[20]" valueReference="300019" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="r_b[21]" valueReference="300020" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="r_b[22]" valueReference="300021" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="r_b[23]" valueReference="300022" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="r_b[24]" valueReference="300023" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="r_b[25]" valueReference="300024" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="r_b[26]" valueReference="300025" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="r_b[27]" valueReference="300026" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="r_b[28]" valueReference="300027" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="r_b[29]" valueReference="300028" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="r_b[30]" valueReference="300029" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="r_b[31]" valueReference="300030" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="z_b[1]" valueReference="400000" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="z_b[2]" valueReference="400001" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="z_b[3]" valueReference="400002" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="z_b[4]" valueReference="400003" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="z_b[5]" valueReference="400004" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="z_b[6]" valueReference="400005" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="z_b[7]" valueReference="400006" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="z_b[8]" valueReference="400007" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="z_b[9]" valueReference="400008" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="z_b[10]" valueReference="400009" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="z_b[11]" valueReference="400010" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="z_b[12]" valueReference="400011" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="z_b[13]" valueReference="400012" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="z_b[14]" valueReference="400013" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="z_b[15]" valueReference="400014" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="z_b[16]" valueReference="400015" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="z_b[17]" valueReference="400016" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="z_b[18]" valueReference="400017" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="z_b[19]" valueReference="400018" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="z_b[20]" valueReference="400019" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="z_b[21]" valueReference="400020" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="z_b[22]" valueReference="400021" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="z_b[23]" valueReference="400022" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="z_b[24]" valueReference="400023" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="z_b[25]" valueReference="400024" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="z_b[26]" valueReference="400025" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="z_b[27]" valueReference="400026" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="z_b[28]" valueReference="400027" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="z_b[29]" valueReference="400028" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="z_b[30]" valueReference="400029" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="z_b[31]" valueReference="400030" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
