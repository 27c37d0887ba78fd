<?xml version="1.0" encoding="UTF-8"?>
<!-- The source of truth for the VocalTract FMU interface (build.rs reads it). -->
<fmiModelDescription fmiVersion="2.0" modelName="VocalTract" guid="{a7c3e1d2-5b4f-4e6a-9c8d-2f1e0b3a4c5d}"
  description="Wave-reflection (Kelly-Lochbaum) vocal tract with wall losses and lip radiation, built-in MRI vowels (Story, Titze and Hoffman 1996), and a glottal-end wave port."
  generationTool="VocalFold" version="0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="VocalTract" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid input or parameter, illegal call sequence, numerical failure."/>
    <Category name="logStatusWarning" description="Warnings."/>
    <Category name="logCalls" description="A trace of the FMI calls (debug logging)."/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="2.2675736961451248e-05"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="wave_in" valueReference="1" causality="input" variability="continuous" description="Pressure wave entering the tract at its glottal end (from VocalFold.fmu wave_supra_out)."><Real unit="Pa" start="0" min="-1000000.0" max="1000000.0"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="wave_out" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Pressure wave leaving the tract at its glottal end, toward the glottis (to VocalFold.fmu wave_supra_in)."><Real unit="Pa"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="p_rad" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Radiated sound pressure at distance, p = rho/(2 pi r) dU_lips/dt (a baffled piston radiating into a half space; Flanagan 1972)."><Real unit="Pa"/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="u_lips" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Volume velocity leaving the lips."><Real unit="m3/s"/></ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="p_glottal_end" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Acoustic pressure at the glottal end of the tract, wave_in + wave_out."><Real unit="Pa"/></ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="A_glottal_end" valueReference="20" causality="calculatedParameter" variability="fixed" initial="calculated" description="Area of the tract section that meets the glottis: set VocalFold.fmu A_supra to it."><Real unit="m2"/></ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="tract_length" valueReference="21" causality="calculatedParameter" variability="fixed" initial="calculated" description="Length of the simulated tube (after the port-delay compensation)."><Real unit="m"/></ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="n_sections" valueReference="22" causality="calculatedParameter" variability="fixed" initial="calculated" description="Number of tube sections simulated."><Integer/></ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="vowel" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Built-in area function (Story, Titze and Hoffman 1996, one adult male, MRI): a, i, u, ae, ih, eh, ah, ao, o, uh, er (ARPAbet-like names: a = /A/ as in hot, ae = /ae/ as in had). Ignored when area_file is set."><String start="a"/></ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="area_file" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="A CSV area function (header length_cm,area_cm2, one row per section from the glottis to the lips; README); empty: the built-in vowel. Relative paths are taken from the FMU resources folder."><String start=""/></ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="c_air" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Speed of sound in the airways at body temperature (Story 1995; LeTalker: 350 m/s)."><Real unit="m/s" start="350" min="100" max="1000"/></ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="rho_air" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Air density (the same as VocalFold.fmu&#x27;s, so that the port impedances match)."><Real unit="kg/m3" start="1.2" min="0.1" max="10"/></ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="sample_rate" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Sample rate of the wave tube; sections are c_air / (2 sample_rate) long (0.397 cm at 44.1 kHz, the section length of Story et al. 1996). Communication steps must be whole samples."><Real unit="Hz" start="44100" min="8000" max="400000"/></ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="wall_loss" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Wall and viscous loss kappa: each wave is attenuated by 1 - kappa sqrt(pi/A) dz per section (Titze 2006 eq. 6.129, kappa = 0.007; Tokuda et al. 2010). 0: lossless."><Real unit="1" start="0.007" min="0" max="0.1"/></ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="port_delay" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Samples of delay the master adds on each link (1 for a Jacobi master such as FMPy&#x27;s SSP runner, 0 for none): the tube drops c_air port_delay / sample_rate of its own length at the glottal end so that its acoustic length stays right (COUPLING.md)."><Integer start="1" min="0" max="4"/></ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="radiation" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Lip radiation into a baffle (Ishizaka and Flanagan 1972 R-L load as a first-order filter); false: an ideally open end (p = 0)."><Boolean start="true"/></ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="distance" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Distance from the lips at which p_rad is given."><Real unit="m" start="0.3" min="0.01" max="100"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
