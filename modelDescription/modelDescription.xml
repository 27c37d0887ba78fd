<?xml version="1.0" encoding="UTF-8"?>
<!-- The source of truth for the FMU interface: build.rs generates the value-reference table and GUID from this file. -->
<fmiModelDescription fmiVersion="2.0" modelName="VocalFold" guid="{6f1c2a9e-3b7d-4e85-9a41-0c5d2e7b8f13}"
  description="Finite-element model of a pair of human vocal folds (three-layer, transversely isotropic, plane strain) driven by quasi-steady Bernoulli airflow, after Greiss 2015."
  generationTool="VocalFold" version="0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="VocalFold" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Pa.s"><BaseUnit kg="1" m="-1" s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid input or parameter, illegal call sequence, numerical failure."/>
    <Category name="logStatusWarning" description="Warnings."/>
    <Category name="logCalls" description="A trace of the FMI calls (debug logging)."/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.3" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="p_sub" valueReference="1" causality="input" variability="continuous" description="Subglottal (lung-side) static pressure, gauge."><Real unit="Pa" start="800"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="p_supra" valueReference="2" causality="input" variability="continuous" description="Supraglottal static pressure, gauge (0 without a vocal tract; thesis Table 3.1)."><Real unit="Pa" start="0"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="Q" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Glottal volume flow rate, positive inferior to superior."><Real unit="m3/s"/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="A_min" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Minimum glottal cross-sectional area (fold length times minimum gap)."><Real unit="m2"/></ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gap_min" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Minimum distance between the two medial surfaces."><Real unit="m"/></ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x_sep" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Inferior-superior position of flow separation (of the closure when closed)."><Real unit="m"/></ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="left.probe_ux" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Left fold probe node (medial surface, 0.9 of the thickness up): inferior-superior displacement."><Real unit="m"/></ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="left.probe_uy" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Left fold probe node: medial-lateral displacement, positive lateral (opening)."><Real unit="m"/></ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="right.probe_ux" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Right fold probe node: inferior-superior displacement."><Real unit="m"/></ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="right.probe_uy" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Right fold probe node: medial-lateral displacement, positive lateral (opening)."><Real unit="m"/></ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="n_contact" valueReference="20" causality="output" variability="discrete" initial="calculated" description="Number of medial-surface nodes (both folds) held on the contact line."><Integer/></ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="closed" valueReference="21" causality="output" variability="discrete" initial="calculated" description="True while the glottis is closed (gap within 10 % of the contact-line separation): no flow."><Boolean/></ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="rho_air" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Air density (thesis Table 3.1)."><Real unit="kg/m3" start="1.2"/></ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="mu_air" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Air dynamic viscosity (PARAMETERS.md)."><Real unit="Pa.s" start="1.8e-05"/></ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="alpha_vc" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Vena-contracta loss factor alpha (thesis eq. 3.8: 1.25, mid of the reported 1.0-1.5)."><Real unit="1" start="1.25"/></ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="gamma_sep" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Separation area ratio A_S/A_min (thesis text: 1.2; reported range 1.1-1.5)."><Real unit="1" start="1.2"/></ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="viscous_loss" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Include the Poiseuille wall-friction loss 12 mu Q l_g^2 dx / A^3 (Ishizaka and Flanagan 1972), consistently in Q and p."><Boolean start="true"/></ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="fold_length" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Anterior-posterior length of the folds: plane-strain thickness and glottal length l_g (PARAMETERS.md: 1.4 cm)."><Real unit="m" start="0.014"/></ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="rayleigh_alpha" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Mass-proportional Rayleigh damping a in C = a M + b K (after Hunter, Titze and Alipour 2004)."><Real unit="1/s" start="10"/></ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rayleigh_beta" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional Rayleigh damping b (calibrated: damping ratio about 0.05-0.1 at 100-300 Hz; README)."><Real unit="s" start="7e-05"/></ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="ap_term" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Add the anterior-posterior string stiffness G_z (pi/L)^2 int N^T N dA of each layer (Alipour et al. 2000)."><Boolean start="true"/></ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="mesh_size" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Triangle edge length at the medial surface (grows to twice that at the lateral face)."><Real unit="m" start="0.0003"/></ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="dt" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Largest internal Newmark step; each communication step is split into equal steps no larger (default 1/44100 s)."><Real unit="s" start="2.2675736961451248e-05"/></ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="contact_offset" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Distance of each fold's rigid contact line from the midline (thesis eq. 2.51)."><Real unit="m" start="1e-05"/></ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="left.stiffness_factor" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Factor on all moduli of the left fold (1 = symmetric pair)."><Real unit="1" start="1"/></ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="right.stiffness_factor" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Factor on all moduli of the right fold (1 = symmetric pair)."><Real unit="1" start="1"/></ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="cover.E_p" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Cover transverse Young modulus: half of Alipour, Berry and Titze 2000 (2041 Pa), calibrated for self-oscillation as PARAMETERS.md advises (README, Calibration)."><Real unit="Pa" start="1020"/></ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="cover.E_z" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Cover longitudinal Young modulus: about 20 E_p (later three-layer models), halved with E_p (README, Calibration)."><Real unit="Pa" start="20000"/></ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="cover.G_z" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Cover longitudinal shear modulus: half of Alipour et al. 2000 (10 kPa), calibrated (README, Calibration)."><Real unit="Pa" start="5000"/></ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="cover.nu_p" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Cover transverse Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3"/></ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="cover.nu_zp" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="Cover longitudinal Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3"/></ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="cover.rho" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="Cover density (PARAMETERS.md: 1030)."><Real unit="kg/m3" start="1030"/></ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="ligament.E_p" valueReference="130" causality="parameter" variability="fixed" initial="exact" description="Ligament transverse Young modulus (Alipour, Berry and Titze 2000)."><Real unit="Pa" start="3306"/></ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="ligament.E_z" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="Ligament longitudinal Young modulus (about 20 E_p, later three-layer models)."><Real unit="Pa" start="66000"/></ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="ligament.G_z" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="Ligament longitudinal shear modulus (Alipour et al. 2000)."><Real unit="Pa" start="40000"/></ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="ligament.nu_p" valueReference="133" causality="parameter" variability="fixed" initial="exact" description="Ligament transverse Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3"/></ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="ligament.nu_zp" valueReference="134" causality="parameter" variability="fixed" initial="exact" description="Ligament longitudinal Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3"/></ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="ligament.rho" valueReference="135" causality="parameter" variability="fixed" initial="exact" description="Ligament density (PARAMETERS.md: 1030)."><Real unit="kg/m3" start="1030"/></ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="body.E_p" valueReference="140" causality="parameter" variability="fixed" initial="exact" description="Body transverse Young modulus (Alipour, Berry and Titze 2000)."><Real unit="Pa" start="3990"/></ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="body.E_z" valueReference="141" causality="parameter" variability="fixed" initial="exact" description="Body longitudinal Young modulus (about 20 E_p, later three-layer models)."><Real unit="Pa" start="80000"/></ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="body.G_z" valueReference="142" causality="parameter" variability="fixed" initial="exact" description="Body longitudinal shear modulus (Alipour et al. 2000)."><Real unit="Pa" start="12000"/></ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="body.nu_p" valueReference="143" causality="parameter" variability="fixed" initial="exact" description="Body transverse Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3"/></ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="body.nu_zp" valueReference="144" causality="parameter" variability="fixed" initial="exact" description="Body longitudinal Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3"/></ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="body.rho" valueReference="145" causality="parameter" variability="fixed" initial="exact" description="Body density (PARAMETERS.md: 1030)."><Real unit="kg/m3" start="1030"/></ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="profile_file" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Three-layer profile JSON (see README); empty: the default profile in resources/. Relative paths are taken from the FMU resources folder."><String start=""/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
