<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bubble_fluid (compliant_sphere)" guid="{90c4b4d7-20c1-c9f1-60f7-1c8623ab4170}" description="Axisymmetric boundary-element bubble model; scene compliant_sphere" generationTool="bubble-cosim 0.2.0" version="0.2.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="m_if[1]" valueReference="700000" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="m_if[2]" valueReference="700001" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="m_if[3]" valueReference="700002" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="m_if[4]" valueReference="700003" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="m_if[5]" valueReference="700004" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="m_if[6]" valueReference="700005" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="m_if[7]" valueReference="700006" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="m_if[8]" valueReference="700007" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="m_if[9]" valueReference="700008" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="m_if[10]" valueReference="700009" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="m_if[11]" valueReference="700010" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="m_if[12]" valueReference="700011" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="m_if[13]" valueReference="700012" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="m_if[14]" valueReference="700013" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="m_if[15]" valueReference="700014" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="m_if[16]" valueReference="700015" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="m_if[17]" valueReference="700016" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="m_if[18]" valueReference="700017" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="m_if[19]" valueReference="700018" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="m_if[20]" valueReference="700019" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="m_if[21]" valueReference="700020" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="m_if[22]" valueReference="700021" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="m_if[23]" valueReference="700022" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="m_if[24]" valueReference="700023" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="m_if[25]" valueReference="700024" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="m_if[26]" valueReference="700025" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="m_if[27]" valueReference="700026" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="m_if[28]" valueReference="700027" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="m_if[29]" valueReference="700028" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="m_if[30]" valueReference="700029" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="m_if[31]" valueReference="700030" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="m_if[32]" valueReference="700031" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="m_if[33]" valueReference="700032" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="m_if[34]" valueReference="700033" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="m_if[35]" valueReference="700034" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="m_if[36]" valueReference="700035" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="m_if[37]" valueReference="700036" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="m_if[38]" valueReference="700037" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="m_if[39]" valueReference="700038" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="m_if[40]" valueReference="700039" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="m_if[41]" valueReference="700040" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="m_if[42]" valueReference="700041" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="m_if[43]" valueReference="700042" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="m_if[44]" valueReference="700043" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="m_if[45]" valueReference="700044" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="m_if[46]" valueReference="700045" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="m_if[47]" valueReference="700046" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="m_if[48]" valueReference="700047" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="m_if[49]" valueReference="700048" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="m_if[50]" valueReference="700049" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="m_if[51]" valueReference="700050" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="m_if[52]" valueReference="700051" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="m_if[53]" valueReference="700052" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="m_if[54]" valueReference="700053" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="m_if[55]" valueReference="700054" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="m_if[56]" valueReference="700055" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="m_if[57]" valueReference="700056" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="m_if[58]" valueReference="700057" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="m_if[59]" valueReference="700058" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="m_if[60]" valueReference="700059" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="m_if[61]" valueReference="700060" description="structure mass per area behind the interface node (locally reacting start); 1e300 = rigid" causality="parameter" variability="fixed">
      <Real unit="1" start="1e300"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="vn[1]" valueReference="100000" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="vn[2]" valueReference="100001" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="vn[3]" valueReference="100002" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="vn[4]" valueReference="100003" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="vn[5]" valueReference="100004" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="vn[6]" valueReference="100005" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="vn[7]" valueReference="100006" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="vn[8]" valueReference="100007" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="vn[9]" valueReference="100008" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="vn[10]" valueReference="100009" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="vn[11]" valueReference="100010" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="vn[12]" valueReference="100011" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="vn[13]" valueReference="100012" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="vn[14]" valueReference="100013" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="vn[15]" valueReference="100014" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="vn[16]" valueReference="100015" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="vn[17]" valueReference="100016" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="vn[18]" valueReference="100017" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="vn[19]" valueReference="100018" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="vn[20]" valueReference="100019" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="vn[21]" valueReference="100020" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="vn[22]" valueReference="100021" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="vn[23]" valueReference="100022" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="vn[24]" valueReference="100023" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="vn[25]" valueReference="100024" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="vn[26]" valueReference="100025" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="vn[27]" valueReference="100026" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="vn[28]" valueReference="100027" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="vn[29]" valueReference="100028" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="vn[30]" valueReference="100029" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="vn[31]" valueReference="100030" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="vn[32]" valueReference="100031" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="vn[33]" valueReference="100032" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="vn[34]" valueReference="100033" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="vn[35]" valueReference="100034" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="vn[36]" valueReference="100035" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="vn[37]" valueReference="100036" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="vn[38]" valueReference="100037" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="vn[39]" valueReference="100038" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="vn[40]" valueReference="100039" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="vn[41]" valueReference="100040" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="vn[42]" valueReference="100041" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="vn[43]" valueReference="100042" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="vn[44]" valueReference="100043" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="vn[45]" valueReference="100044" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="vn[46]" valueReference="100045" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="vn[47]" valueReference="100046" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="vn[48]" valueReference="100047" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="vn[49]" valueReference="100048" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="vn[50]" valueReference="100049" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="vn[51]" valueReference="100050" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="vn[52]" valueReference="100051" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="vn[53]" valueReference="100052" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="vn[54]" valueReference="100053" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="vn[55]" valueReference="100054" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="vn[56]" valueReference="100055" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="vn[57]" valueReference="100056" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="vn[58]" valueReference="100057" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="vn[59]" valueReference="100058" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="vn[60]" valueReference="100059" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="vn[61]" valueReference="100060" description="structure normal velocity, positive into the fluid (dphi/dn = -vn)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="p[1]" valueReference="200000" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="p[2]" valueReference="200001" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="p[3]" valueReference="200002" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="p[4]" valueReference="200003" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="p[5]" valueReference="200004" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="p[6]" valueReference="200005" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="p[7]" valueReference="200006" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="p[8]" valueReference="200007" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="p[9]" valueReference="200008" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="p[10]" valueReference="200009" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="p[11]" valueReference="200010" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="p[12]" valueReference="200011" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="p[13]" valueReference="200012" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="p[14]" valueReference="200013" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="p[15]" valueReference="200014" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="p[16]" valueReference="200015" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="p[17]" valueReference="200016" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="p[18]" valueReference="200017" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="p[19]" valueReference="200018" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="p[20]" valueReference="200019" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="p[21]" valueReference="200020" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="p[22]" valueReference="200021" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="p[23]" valueReference="200022" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="p[24]" valueReference="200023" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="p[25]" valueReference="200024" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="p[26]" valueReference="200025" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="p[27]" valueReference="200026" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="p[28]" valueReference="200027" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="p[29]" valueReference="200028" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="p[30]" valueReference="200029" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="p[31]" valueReference="200030" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="p[32]" valueReference="200031" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="p[33]" valueReference="200032" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="p[34]" valueReference="200033" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="p[35]" valueReference="200034" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="p[36]" valueReference="200035" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="p[37]" valueReference="200036" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="p[38]" valueReference="200037" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="p[39]" valueReference="200038" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="p[40]" valueReference="200039" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="p[41]" valueReference="200040" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="p[42]" valueReference="200041" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="p[43]" valueReference="200042" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="p[44]" valueReference="200043" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="p[45]" valueReference="200044" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="p[46]" valueReference="200045" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="p[47]" valueReference="200046" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="p[48]" valueReference="200047" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="p[49]" valueReference="200048" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="p[50]" valueReference="200049" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="p[51]" valueReference="200050" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="p[52]" valueReference="200051" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="p[53]" valueReference="200052" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="p[54]" valueReference="200053" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="p[55]" valueReference="200054" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="p[56]" valueReference="200055" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="p[57]" valueReference="200056" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="p[58]" valueReference="200057" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="p[59]" valueReference="200058" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="p[60]" valueReference="200059" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="p[61]" valueReference="200060" description="absolute pressure on the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="z_north" valueReference="1000" description="height of the bubble&apos;s north pole" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="z_south" valueReference="1001" description="height of the bubble&apos;s south pole" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="volume" valueReference="1002" description="bubble volume" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="p_gas" valueReference="1003" description="pressure in the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="speed_max" valueReference="1004" description="largest fluid speed on the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="r_eq" valueReference="1005" description="equivalent radius (3V/(4 pi))^(1/3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="dt_next" valueReference="1006" description="the model&apos;s next step by its step rule" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="collapse_height" valueReference="1007" description="height where the poles met (before the collapse: the mid-point of the poles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="collapse_time" valueReference="1008" description="time when the poles met (before the collapse: the current time)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="z_centroid" valueReference="1009" description="height of the bubble&apos;s centroid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="jet_direction" valueReference="1010" description="+1 jet upward, -1 downward, 0 none yet" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="end_state" valueReference="1011" description="how the bubble&apos;s run ended: 0 running or failed, 1 poles met, 2 minimum volume reached, 3 contact with the wall, 4 with the sphere, 5 with the structure" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="energy" valueReference="1012" description="total energy of bubble and fluid, KE + p_inf V + gas energy (- the hydrostatic work with gravity); conserved without a structure" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="collapse_extrapolated" valueReference="1013" description="time over which the collapse time and height were extrapolated from the last valid state (0 when measured)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="w_north" valueReference="1014" description="axial velocity of the north pole (positive up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="w_south" valueReference="1015" description="axial velocity of the south pole (positive up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="jet_speed" valueReference="1016" description="speed of the pole leading the collapse, max(-w_north, w_south, 0): at the last state before the poles meet, the jet speed at impact" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="kelvin_impulse_z" valueReference="1017" description="axial Kelvin impulse of the bubble, rho * integral(phi n_z dS), n out of the fluid (into the bubble); positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="collapsed" valueReference="2000" description="the poles have met" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="r_b[1]" valueReference="300000" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="r_b[2]" valueReference="300001" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="r_b[3]" valueReference="300002" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="r_b[4]" valueReference="300003" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="r_b[5]" valueReference="300004" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="r_b[6]" valueReference="300005" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="r_b[7]" valueReference="300006" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="r_b[8]" valueReference="300007" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="r_b[9]" valueReference="300008" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="r_b[10]" valueReference="300009" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="r_b[11]" valueReference="300010" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="r_b[12]" valueReference="300011" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="r_b[13]" valueReference="300012" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="r_b[14]" valueReference="300013" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="r_b[15]" valueReference="300014" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="r_b[16]" valueReference="300015" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="r_b[17]" valueReference="300016" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="r_b[18]" valueReference="300017" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="r_b[19]" valueReference="300018" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="r_b[20]" valueReference="300019" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="r_b[21]" valueReference="300020" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="r_b[22]" valueReference="300021" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="r_b[23]" valueReference="300022" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="r_b[24]" valueReference="300023" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="r_b[25]" valueReference="300024" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="r_b[26]" valueReference="300025" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="r_b[27]" valueReference="300026" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="r_b[28]" valueReference="300027" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="r_b[29]" valueReference="300028" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="r_b[30]" valueReference="300029" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="r_b[31]" valueReference="300030" description="radial coordinate of bubble node (north to south)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="z_b[1]" valueReference="400000" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="z_b[2]" valueReference="400001" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="z_b[3]" valueReference="400002" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="z_b[4]" valueReference="400003" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="z_b[5]" valueReference="400004" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="z_b[6]" valueReference="400005" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="z_b[7]" valueReference="400006" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="z_b[8]" valueReference="400007" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="z_b[9]" valueReference="400008" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="z_b[10]" valueReference="400009" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="z_b[11]" valueReference="400010" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="z_b[12]" valueReference="400011" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="z_b[13]" valueReference="400012" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="z_b[14]" valueReference="400013" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="z_b[15]" valueReference="400014" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="z_b[16]" valueReference="400015" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="z_b[17]" valueReference="400016" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="z_b[18]" valueReference="400017" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="z_b[19]" valueReference="400018" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="z_b[20]" valueReference="400019" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="z_b[21]" valueReference="400020" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="z_b[22]" valueReference="400021" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="z_b[23]" valueReference="400022" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="z_b[24]" valueReference="400023" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="z_b[25]" valueReference="400024" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="z_b[26]" valueReference="400025" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="z_b[27]" valueReference="400026" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="z_b[28]" valueReference="400027" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="z_b[29]" valueReference="400028" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="z_b[30]" valueReference="400029" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="z_b[31]" valueReference="400030" description="axial coordinate of bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="r_if[1]" valueReference="500000" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="r_if[2]" valueReference="500001" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="r_if[3]" valueReference="500002" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="r_if[4]" valueReference="500003" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="r_if[5]" valueReference="500004" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="r_if[6]" valueReference="500005" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="r_if[7]" valueReference="500006" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="r_if[8]" valueReference="500007" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="r_if[9]" valueReference="500008" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="r_if[10]" valueReference="500009" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="r_if[11]" valueReference="500010" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="r_if[12]" valueReference="500011" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="r_if[13]" valueReference="500012" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="r_if[14]" valueReference="500013" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="r_if[15]" valueReference="500014" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="r_if[16]" valueReference="500015" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="r_if[17]" valueReference="500016" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="r_if[18]" valueReference="500017" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="r_if[19]" valueReference="500018" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="r_if[20]" valueReference="500019" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="r_if[21]" valueReference="500020" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="r_if[22]" valueReference="500021" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="r_if[23]" valueReference="500022" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="r_if[24]" valueReference="500023" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="r_if[25]" valueReference="500024" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="r_if[26]" valueReference="500025" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="r_if[27]" valueReference="500026" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="r_if[28]" valueReference="500027" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="r_if[29]" valueReference="500028" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="r_if[30]" valueReference="500029" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="r_if[31]" valueReference="500030" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="r_if[32]" valueReference="500031" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="r_if[33]" valueReference="500032" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="r_if[34]" valueReference="500033" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="r_if[35]" valueReference="500034" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="r_if[36]" valueReference="500035" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="r_if[37]" valueReference="500036" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="r_if[38]" valueReference="500037" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="r_if[39]" valueReference="500038" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="r_if[40]" valueReference="500039" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="r_if[41]" valueReference="500040" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="r_if[42]" valueReference="500041" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="r_if[43]" valueReference="500042" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="r_if[44]" valueReference="500043" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="r_if[45]" valueReference="500044" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="r_if[46]" valueReference="500045" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="r_if[47]" valueReference="500046" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="r_if[48]" valueReference="500047" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="r_if[49]" valueReference="500048" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="r_if[50]" valueReference="500049" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="r_if[51]" valueReference="500050" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="r_if[52]" valueReference="500051" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="r_if[53]" valueReference="500052" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="r_if[54]" valueReference="500053" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="r_if[55]" valueReference="500054" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="r_if[56]" valueReference="500055" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="r_if[57]" valueReference="500056" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="r_if[58]" valueReference="500057" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="r_if[59]" valueReference="500058" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="r_if[60]" valueReference="500059" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="r_if[61]" valueReference="500060" description="radial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="z_if[1]" valueReference="600000" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="z_if[2]" valueReference="600001" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="z_if[3]" valueReference="600002" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="z_if[4]" valueReference="600003" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="z_if[5]" valueReference="600004" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="z_if[6]" valueReference="600005" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="z_if[7]" valueReference="600006" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="z_if[8]" valueReference="600007" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="z_if[9]" valueReference="600008" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="z_if[10]" valueReference="600009" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="z_if[11]" valueReference="600010" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="z_if[12]" valueReference="600011" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="z_if[13]" valueReference="600012" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="z_if[14]" valueReference="600013" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="z_if[15]" valueReference="600014" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="z_if[16]" valueReference="600015" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="z_if[17]" valueReference="600016" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="z_if[18]" valueReference="600017" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="z_if[19]" valueReference="600018" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="z_if[20]" valueReference="600019" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="z_if[21]" valueReference="600020" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="z_if[22]" valueReference="600021" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="z_if[23]" valueReference="600022" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="z_if[24]" valueReference="600023" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="z_if[25]" valueReference="600024" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="z_if[26]" valueReference="600025" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="z_if[27]" valueReference="600026" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="z_if[28]" valueReference="600027" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="z_if[29]" valueReference="600028" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="z_if[30]" valueReference="600029" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="z_if[31]" valueReference="600030" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="z_if[32]" valueReference="600031" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="z_if[33]" valueReference="600032" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="z_if[34]" valueReference="600033" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="z_if[35]" valueReference="600034" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="z_if[36]" valueReference="600035" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="z_if[37]" valueReference="600036" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="z_if[38]" valueReference="600037" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="z_if[39]" valueReference="600038" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="z_if[40]" valueReference="600039" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="z_if[41]" valueReference="600040" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="z_if[42]" valueReference="600041" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="z_if[43]" valueReference="600042" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="z_if[44]" valueReference="600043" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="z_if[45]" valueReference="600044" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="z_if[46]" valueReference="600045" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="z_if[47]" valueReference="600046" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="z_if[48]" valueReference="600047" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="z_if[49]" valueReference="600048" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="z_if[50]" valueReference="600049" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="z_if[51]" valueReference="600050" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="z_if[52]" valueReference="600051" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="z_if[53]" valueReference="600052" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="z_if[54]" valueReference="600053" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="z_if[55]" valueReference="600054" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="z_if[56]" valueReference="600055" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="z_if[57]" valueReference="600056" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="z_if[58]" valueReference="600057" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="z_if[59]" valueReference="600058" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="z_if[60]" valueReference="600059" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="z_if[61]" valueReference="600060" description="axial coordinate of the interface node" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="phi_b[1]" valueReference="800000" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="phi_b[2]" valueReference="800001" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="phi_b[3]" valueReference="800002" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="phi_b[4]" valueReference="800003" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="phi_b[5]" valueReference="800004" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="phi_b[6]" valueReference="800005" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="phi_b[7]" valueReference="800006" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="phi_b[8]" valueReference="800007" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="phi_b[9]" valueReference="800008" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="phi_b[10]" valueReference="800009" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="phi_b[11]" valueReference="800010" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="phi_b[12]" valueReference="800011" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="phi_b[13]" valueReference="800012" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="phi_b[14]" valueReference="800013" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="phi_b[15]" valueReference="800014" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="phi_b[16]" valueReference="800015" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="phi_b[17]" valueReference="800016" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="phi_b[18]" valueReference="800017" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="phi_b[19]" valueReference="800018" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="phi_b[20]" valueReference="800019" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="phi_b[21]" valueReference="800020" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="phi_b[22]" valueReference="800021" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="phi_b[23]" valueReference="800022" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="phi_b[24]" valueReference="800023" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="phi_b[25]" valueReference="800024" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="phi_b[26]" valueReference="800025" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="phi_b[27]" valueReference="800026" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="phi_b[28]" valueReference="800027" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="phi_b[29]" valueReference="800028" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="phi_b[30]" valueReference="800029" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="phi_b[31]" valueReference="800030" description="velocity potential at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="vn_b[1]" valueReference="900000" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="vn_b[2]" valueReference="900001" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="vn_b[3]" valueReference="900002" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="vn_b[4]" valueReference="900003" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="vn_b[5]" valueReference="900004" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="vn_b[6]" valueReference="900005" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="vn_b[7]" valueReference="900006" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="vn_b[8]" valueReference="900007" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="vn_b[9]" valueReference="900008" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="vn_b[10]" valueReference="900009" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="vn_b[11]" valueReference="900010" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="vn_b[12]" valueReference="900011" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="vn_b[13]" valueReference="900012" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="vn_b[14]" valueReference="900013" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="vn_b[15]" valueReference="900014" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="vn_b[16]" valueReference="900015" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="vn_b[17]" valueReference="900016" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="vn_b[18]" valueReference="900017" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="vn_b[19]" valueReference="900018" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="vn_b[20]" valueReference="900019" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="vn_b[21]" valueReference="900020" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="vn_b[22]" valueReference="900021" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="vn_b[23]" valueReference="900022" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="vn_b[24]" valueReference="900023" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="vn_b[25]" valueReference="900024" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="vn_b[26]" valueReference="900025" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="vn_b[27]" valueReference="900026" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="vn_b[28]" valueReference="900027" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="vn_b[29]" valueReference="900028" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="vn_b[30]" valueReference="900029" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="vn_b[31]" valueReference="900030" description="normal velocity of the bubble surface at the node, positive out of the bubble" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="speed_b[1]" valueReference="1000000" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="speed_b[2]" valueReference="1000001" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="speed_b[3]" valueReference="1000002" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="speed_b[4]" valueReference="1000003" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="speed_b[5]" valueReference="1000004" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="speed_b[6]" valueReference="1000005" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="speed_b[7]" valueReference="1000006" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="speed_b[8]" valueReference="1000007" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="speed_b[9]" valueReference="1000008" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="speed_b[10]" valueReference="1000009" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="speed_b[11]" valueReference="1000010" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="speed_b[12]" valueReference="1000011" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="speed_b[13]" valueReference="1000012" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="speed_b[14]" valueReference="1000013" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="speed_b[15]" valueReference="1000014" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="speed_b[16]" valueReference="1000015" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="speed_b[17]" valueReference="1000016" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="speed_b[18]" valueReference="1000017" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="speed_b[19]" valueReference="1000018" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="speed_b[20]" valueReference="1000019" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="speed_b[21]" valueReference="1000020" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="speed_b[22]" valueReference="1000021" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="speed_b[23]" valueReference="1000022" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="speed_b[24]" valueReference="1000023" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="speed_b[25]" valueReference="1000024" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="speed_b[26]" valueReference="1000025" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="speed_b[27]" valueReference="1000026" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="speed_b[28]" valueReference="1000027" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="speed_b[29]" valueReference="1000028" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="speed_b[30]" valueReference="1000029" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="speed_b[31]" valueReference="1000030" description="fluid speed |grad phi| at the bubble node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="phi_if[1]" valueReference="1100000" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="phi_if[2]" valueReference="1100001" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="phi_if[3]" valueReference="1100002" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="phi_if[4]" valueReference="1100003" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="phi_if[5]" valueReference="1100004" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="phi_if[6]" valueReference="1100005" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="phi_if[7]" valueReference="1100006" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="phi_if[8]" valueReference="1100007" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="phi_if[9]" valueReference="1100008" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="phi_if[10]" valueReference="1100009" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="phi_if[11]" valueReference="1100010" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="phi_if[12]" valueReference="1100011" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="phi_if[13]" valueReference="1100012" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="phi_if[14]" valueReference="1100013" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="phi_if[15]" valueReference="1100014" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="phi_if[16]" valueReference="1100015" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="phi_if[17]" valueReference="1100016" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="phi_if[18]" valueReference="1100017" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="phi_if[19]" valueReference="1100018" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="phi_if[20]" valueReference="1100019" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="phi_if[21]" valueReference="1100020" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="phi_if[22]" valueReference="1100021" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="phi_if[23]" valueReference="1100022" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="phi_if[24]" valueReference="1100023" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="phi_if[25]" valueReference="1100024" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="phi_if[26]" valueReference="1100025" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="phi_if[27]" valueReference="1100026" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="phi_if[28]" valueReference="1100027" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="phi_if[29]" valueReference="1100028" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="phi_if[30]" valueReference="1100029" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="phi_if[31]" valueReference="1100030" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="phi_if[32]" valueReference="1100031" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="phi_if[33]" valueReference="1100032" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="phi_if[34]" valueReference="1100033" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="phi_if[35]" valueReference="1100034" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="phi_if[36]" valueReference="1100035" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="phi_if[37]" valueReference="1100036" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="phi_if[38]" valueReference="1100037" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="phi_if[39]" valueReference="1100038" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="phi_if[40]" valueReference="1100039" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="phi_if[41]" valueReference="1100040" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="phi_if[42]" valueReference="1100041" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="phi_if[43]" valueReference="1100042" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="phi_if[44]" valueReference="1100043" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="phi_if[45]" valueReference="1100044" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="phi_if[46]" valueReference="1100045" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="phi_if[47]" valueReference="1100046" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="phi_if[48]" valueReference="1100047" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="phi_if[49]" valueReference="1100048" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="phi_if[50]" valueReference="1100049" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="phi_if[51]" valueReference="1100050" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="phi_if[52]" valueReference="1100051" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="phi_if[53]" valueReference="1100052" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="phi_if[54]" valueReference="1100053" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="phi_if[55]" valueReference="1100054" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="phi_if[56]" valueReference="1100055" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="phi_if[57]" valueReference="1100056" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="phi_if[58]" valueReference="1100057" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="phi_if[59]" valueReference="1100058" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="phi_if[60]" valueReference="1100059" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="phi_if[61]" valueReference="1100060" description="velocity potential at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="speed_if[1]" valueReference="1200000" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="speed_if[2]" valueReference="1200001" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="speed_if[3]" valueReference="1200002" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="speed_if[4]" valueReference="1200003" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="speed_if[5]" valueReference="1200004" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="speed_if[6]" valueReference="1200005" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="speed_if[7]" valueReference="1200006" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="speed_if[8]" valueReference="1200007" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="speed_if[9]" valueReference="1200008" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="speed_if[10]" valueReference="1200009" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="speed_if[11]" valueReference="1200010" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="speed_if[12]" valueReference="1200011" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="speed_if[13]" valueReference="1200012" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="speed_if[14]" valueReference="1200013" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="speed_if[15]" valueReference="1200014" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="speed_if[16]" valueReference="1200015" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="speed_if[17]" valueReference="1200016" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="speed_if[18]" valueReference="1200017" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="speed_if[19]" valueReference="1200018" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="speed_if[20]" valueReference="1200019" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="speed_if[21]" valueReference="1200020" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="speed_if[22]" valueReference="1200021" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="speed_if[23]" valueReference="1200022" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="speed_if[24]" valueReference="1200023" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="speed_if[25]" valueReference="1200024" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="speed_if[26]" valueReference="1200025" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="speed_if[27]" valueReference="1200026" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="speed_if[28]" valueReference="1200027" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="speed_if[29]" valueReference="1200028" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="speed_if[30]" valueReference="1200029" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="speed_if[31]" valueReference="1200030" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="speed_if[32]" valueReference="1200031" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="speed_if[33]" valueReference="1200032" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="speed_if[34]" valueReference="1200033" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="speed_if[35]" valueReference="1200034" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="speed_if[36]" valueReference="1200035" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="speed_if[37]" valueReference="1200036" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="speed_if[38]" valueReference="1200037" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="speed_if[39]" valueReference="1200038" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="speed_if[40]" valueReference="1200039" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="speed_if[41]" valueReference="1200040" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="speed_if[42]" valueReference="1200041" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="speed_if[43]" valueReference="1200042" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="speed_if[44]" valueReference="1200043" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="speed_if[45]" valueReference="1200044" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="speed_if[46]" valueReference="1200045" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="speed_if[47]" valueReference="1200046" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="speed_if[48]" valueReference="1200047" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="speed_if[49]" valueReference="1200048" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="speed_if[50]" valueReference="1200049" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="speed_if[51]" valueReference="1200050" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="speed_if[52]" valueReference="1200051" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="speed_if[53]" valueReference="1200052" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="speed_if[54]" valueReference="1200053" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="speed_if[55]" valueReference="1200054" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="speed_if[56]" valueReference="1200055" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="speed_if[57]" valueReference="1200056" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="speed_if[58]" valueReference="1200057" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="speed_if[59]" valueReference="1200058" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="speed_if[60]" valueReference="1200059" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="speed_if[61]" valueReference="1200060" description="fluid speed |grad phi| at the interface node" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="step_jacobian" valueReference="3000" description="true: fmi2GetDirectionalDerivative answers d p[i] / d vn[j] of the communication step just taken (the outputs after the step, the inputs held over it); false (the default, FMI 2.0): the derivative at one communication point, zero (an input acts only through the next step, so no output depends on an input)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
