<?xml version="1.0" encoding="UTF-8"?>
<!-- The source of truth for the FMU interface: build.rs generates the value-reference table and GUID from this file. -->
<fmiModelDescription fmiVersion="2.0" modelName="VocalFold" guid="{6f1c2a9e-3b7d-4e85-9a41-0c5d2e7b8f13}"
  description="Finite-element model of a pair of human vocal folds (three-layer, transversely isotropic, plane strain) driven by quasi-steady Bernoulli airflow, after Greiss 2015."
  generationTool="VocalFold" version="0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="VocalFold" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Pa.s"><BaseUnit kg="1" m="-1" s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="Pa/m"><BaseUnit kg="1" m="-2" s="-2"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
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
    <ScalarVariable name="p_sub" valueReference="1" causality="input" variability="continuous" description="Subglottal (lung-side) static pressure, gauge."><Real unit="Pa" start="800" min="-100000.0" max="100000.0"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="p_supra" valueReference="2" causality="input" variability="continuous" description="Supraglottal static pressure, gauge (0 without a vocal tract; thesis Table 3.1)."><Real unit="Pa" start="0" min="-100000.0" max="100000.0"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="wave_sub_in" valueReference="3" causality="input" variability="continuous" description="Pressure wave arriving at the glottis from the trachea (wave ports; COUPLING.md: f_s)."><Real unit="Pa" start="0" min="-100000.0" max="100000.0"/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wave_supra_in" valueReference="4" causality="input" variability="continuous" description="Pressure wave arriving at the glottis from the vocal tract (wave ports; COUPLING.md: b)."><Real unit="Pa" start="0" min="-100000.0" max="100000.0"/></ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="Q" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Glottal volume flow rate, positive inferior to superior, summed over the coronal slices."><Real unit="m3/s"/></ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="A_min" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Glottal area as seen from above: the integral over the fold length of the smallest gap of each coronal slice (open part only)."><Real unit="m2"/></ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="gap_min" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Smallest distance between the two medial surfaces over all slices (negative: the folds overlap in contact)."><Real unit="m"/></ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="x_sep" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Inferior-superior position of flow separation in the mid-length slice (of the closure when that slice is closed)."><Real unit="m"/></ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="left.probe_ux" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Left fold probe node (medial surface, 0.9 of the thickness up, mid-length): inferior-superior displacement."><Real unit="m"/></ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="left.probe_uy" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Left fold probe node: medial-lateral displacement, positive lateral (opening)."><Real unit="m"/></ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="right.probe_ux" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Right fold probe node: inferior-superior displacement."><Real unit="m"/></ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="right.probe_uy" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Right fold probe node: medial-lateral displacement, positive lateral (opening)."><Real unit="m"/></ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="n_contact" valueReference="20" causality="output" variability="discrete" initial="calculated" description="Number of medial-surface nodes (both folds) in contact at mid-length."><Integer/></ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="closed" valueReference="21" causality="output" variability="discrete" initial="calculated" description="True while the glottis is closed along its whole length: no flow."><Boolean/></ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="contact_force" valueReference="22" causality="output" variability="continuous" initial="calculated" description="Total contact force between the folds (penalty law, summed over the medial surface)."><Real unit="N"/></ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="wave_sub_out" valueReference="23" causality="output" variability="continuous" initial="calculated" description="Pressure wave leaving the glottis into the trachea, b_s = f_s - Z_s Q (wave ports; equals wave_sub_in with pressure ports)."><Real unit="Pa"/></ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="wave_supra_out" valueReference="24" causality="output" variability="continuous" initial="calculated" description="Pressure wave leaving the glottis into the vocal tract, f = b + Z_e Q (wave ports)."><Real unit="Pa"/></ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="p_sub_glottis" valueReference="25" causality="output" variability="continuous" initial="calculated" description="Resolved subglottal pressure at the glottis, 2 f_s - Z_s Q with wave ports, p_sub with pressure ports."><Real unit="Pa"/></ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="p_supra_glottis" valueReference="26" causality="output" variability="continuous" initial="calculated" description="Resolved supraglottal pressure at the glottis, 2 b + Z_e Q with wave ports, p_supra with pressure ports."><Real unit="Pa"/></ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rho_air" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Air density (thesis Table 3.1)."><Real unit="kg/m3" start="1.2" min="0.1" max="10"/></ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="mu_air" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Air dynamic viscosity (PARAMETERS.md)."><Real unit="Pa.s" start="1.8e-05" min="0" max="0.001"/></ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="alpha_vc" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Vena-contracta loss factor alpha (thesis eq. 3.8: 1.25, reported 1.0-1.5), calibrated."><Real unit="1" start="1.2" min="0.5" max="3"/></ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="gamma_sep" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Separation area ratio A_S/A_min (thesis text: 1.2; reported range 1.1-1.5)."><Real unit="1" start="1.2" min="1" max="3"/></ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="viscous_loss" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Include the Poiseuille wall-friction loss 12 mu q dx / (w h^3) of each slice of width w (Ishizaka and Flanagan 1972), consistently in Q and p."><Boolean start="true"/></ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="fold_length" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Anterior-posterior rest length L0 of the folds at zero elongation (Titze and Story 2002, male: 1.6 cm); the length in phonation is L0 (1 + elongation), 1.4 cm at the default posture (PARAMETERS.md)."><Real unit="m" start="0.016" min="0.001" max="0.05"/></ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rayleigh_alpha" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Mass-proportional Rayleigh damping a in C = a M + b K (after Hunter, Titze and Alipour 2004: 10 1/s), calibrated: damping ratio about 0.03 at 200 Hz (README)."><Real unit="1/s" start="28" min="0" max="10000.0"/></ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rayleigh_beta" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Stiffness-proportional Rayleigh damping b, calibrated: damping ratio a/(2 omega) + b omega/2 about 0.03 at 200 Hz (README)."><Real unit="s" start="3e-05" min="0" max="0.01"/></ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="ap_model" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Anterior-posterior model of the 2D section: 1 = string (u, v ~ sin(pi z/L), no motion along z: G_z (pi/L)^2 int N^T N, Alipour et al. 2000); 2 = clamped Ritz section (w ~ sin(2 pi z/L) relaxes the longitudinal shear; within 5 % of the 3D fold, README)."><Integer start="2" min="1" max="2"/></ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="mesh_size" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Triangle edge length at the medial surface (grows to twice that at the lateral face)."><Real unit="m" start="0.0003" min="1e-05" max="0.002"/></ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="dt" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Largest internal Newmark step; each communication step is split into equal steps no larger (default 1/44100 s)."><Real unit="s" start="2.2675736961451248e-05" min="1e-07" max="0.001"/></ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="left.stiffness_factor" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Factor on all moduli and fibre stresses of the left fold (1 = symmetric pair)."><Real unit="1" start="1" min="0.05" max="20"/></ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="right.stiffness_factor" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Factor on all moduli and fibre stresses of the right fold (1 = symmetric pair)."><Real unit="1" start="1" min="0.05" max="20"/></ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="cover.E_p" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Cover transverse Young modulus (Alipour, Berry and Titze 2000: 2041 Pa; Zhang 2016 continuum models: 1-5 kPa), calibrated within its published range (README, Calibration)."><Real unit="Pa" start="1100" min="10" max="10000000.0"/></ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="cover.E_z" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Cover longitudinal Young modulus (about 20 E_p, later three-layer models)."><Real unit="Pa" start="20000" min="10" max="100000000.0"/></ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="cover.G_z" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Cover longitudinal shear modulus (Alipour et al. 2000: 10 kPa; Zhang 2016: 1-40 kPa), calibrated within its published range (README, Calibration)."><Real unit="Pa" start="3000" min="1" max="100000000.0"/></ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="cover.nu_p" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Cover transverse Poisson ratio nu_p (thesis: 0.3; a transversely isotropic tissue may exceed 0.5 in its plane of isotropy, up to 0.9 in Zhang 2014 and later continuum models; the stability check 1 - nu_p - 2 nu_zp^2 E_p/E_z &gt; 0 applies)."><Real unit="1" start="0.35" min="0" max="0.99"/></ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="cover.nu_zp" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="Cover longitudinal Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3" min="0" max="0.499"/></ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="cover.rho" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="Cover density (PARAMETERS.md: 1030)."><Real unit="kg/m3" start="1030" min="100" max="10000.0"/></ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="ligament.E_p" valueReference="130" causality="parameter" variability="fixed" initial="exact" description="Ligament transverse Young modulus (Alipour, Berry and Titze 2000: 3306 Pa), calibrated within its published range (README, Calibration)."><Real unit="Pa" start="1700" min="10" max="10000000.0"/></ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="ligament.E_z" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="Ligament longitudinal Young modulus (about 20 E_p, later three-layer models)."><Real unit="Pa" start="66000" min="10" max="100000000.0"/></ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="ligament.G_z" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="Ligament longitudinal shear modulus (Alipour et al. 2000: 40 kPa; Zhang 2016: 1-40 kPa), calibrated within its published range (README, Calibration)."><Real unit="Pa" start="8000" min="1" max="100000000.0"/></ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="ligament.nu_p" valueReference="133" causality="parameter" variability="fixed" initial="exact" description="Ligament transverse Poisson ratio nu_p (thesis: 0.3; a transversely isotropic tissue may exceed 0.5 in its plane of isotropy, up to 0.9 in Zhang 2014 and later continuum models; the stability check 1 - nu_p - 2 nu_zp^2 E_p/E_z &gt; 0 applies)."><Real unit="1" start="0.3" min="0" max="0.99"/></ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="ligament.nu_zp" valueReference="134" causality="parameter" variability="fixed" initial="exact" description="Ligament longitudinal Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3" min="0" max="0.499"/></ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="ligament.rho" valueReference="135" causality="parameter" variability="fixed" initial="exact" description="Ligament density (PARAMETERS.md: 1030)."><Real unit="kg/m3" start="1030" min="100" max="10000.0"/></ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="body.E_p" valueReference="140" causality="parameter" variability="fixed" initial="exact" description="Body transverse Young modulus (Alipour, Berry and Titze 2000: 3990 Pa; Zhang 2016: 1-8 kPa), calibrated within its published range (README, Calibration)."><Real unit="Pa" start="5000" min="10" max="10000000.0"/></ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="body.E_z" valueReference="141" causality="parameter" variability="fixed" initial="exact" description="Body longitudinal Young modulus (about 20 E_p, later three-layer models)."><Real unit="Pa" start="80000" min="10" max="100000000.0"/></ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="body.G_z" valueReference="142" causality="parameter" variability="fixed" initial="exact" description="Body longitudinal shear modulus (Alipour et al. 2000: 12 kPa), calibrated within its published range (README, Calibration)."><Real unit="Pa" start="11500" min="1" max="100000000.0"/></ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="body.nu_p" valueReference="143" causality="parameter" variability="fixed" initial="exact" description="Body transverse Poisson ratio nu_p (thesis: 0.3; a transversely isotropic tissue may exceed 0.5 in its plane of isotropy, up to 0.9 in Zhang 2014 and later continuum models; the stability check 1 - nu_p - 2 nu_zp^2 E_p/E_z &gt; 0 applies)."><Real unit="1" start="0.3" min="0" max="0.99"/></ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="body.nu_zp" valueReference="144" causality="parameter" variability="fixed" initial="exact" description="Body longitudinal Poisson ratio (thesis: 0.3)."><Real unit="1" start="0.3" min="0" max="0.499"/></ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="body.rho" valueReference="145" causality="parameter" variability="fixed" initial="exact" description="Body density (PARAMETERS.md: 1030)."><Real unit="kg/m3" start="1030" min="100" max="10000.0"/></ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="cover.sigma_0" valueReference="170" causality="parameter" variability="fixed" initial="exact" description="Cover fibre law: stress at rest length sigma_0 (Titze and Story 2002 Table I, ligament; the lamina propria's cover takes the ligament law because the mucosa law (sigma_2 = 30 kPa, eps_2 = -0.35) makes the thin FE cover a taut membrane that flutters at 250-650 Hz (README, Calibration))."><Real unit="Pa" start="400" min="0" max="1000000.0"/></ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="cover.sigma_2" valueReference="171" causality="parameter" variability="fixed" initial="exact" description="Cover fibre law: scale of the exponential part sigma_2 (Titze and Story 2002 Table I, ligament; the lamina propria's cover takes the ligament law because the mucosa law (sigma_2 = 30 kPa, eps_2 = -0.35) makes the thin FE cover a taut membrane that flutters at 250-650 Hz (README, Calibration))."><Real unit="Pa" start="1393" min="0" max="10000000.0"/></ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="cover.eps_1" valueReference="172" causality="parameter" variability="fixed" initial="exact" description="Cover fibre law: strain of zero stress eps_1 (Titze and Story 2002 Table I, ligament; the lamina propria's cover takes the ligament law because the mucosa law (sigma_2 = 30 kPa, eps_2 = -0.35) makes the thin FE cover a taut membrane that flutters at 250-650 Hz (README, Calibration))."><Real unit="1" start="-0.5" min="-0.99" max="-0.01"/></ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="cover.eps_2" valueReference="173" causality="parameter" variability="fixed" initial="exact" description="Cover fibre law: strain where the exponential part begins eps_2 (Titze and Story 2002 Table I, ligament; the lamina propria's cover takes the ligament law because the mucosa law (sigma_2 = 30 kPa, eps_2 = -0.35) makes the thin FE cover a taut membrane that flutters at 250-650 Hz (README, Calibration))."><Real unit="1" start="0.0" min="-0.99" max="1"/></ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="cover.B_fibre" valueReference="174" causality="parameter" variability="fixed" initial="exact" description="Cover fibre law: exponential strain constant B (Titze and Story 2002 Table I, ligament; the lamina propria's cover takes the ligament law because the mucosa law (sigma_2 = 30 kPa, eps_2 = -0.35) makes the thin FE cover a taut membrane that flutters at 250-650 Hz (README, Calibration))."><Real unit="1" start="17" min="0" max="50"/></ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="ligament.sigma_0" valueReference="175" causality="parameter" variability="fixed" initial="exact" description="Ligament fibre law: stress at rest length sigma_0 (Titze and Story 2002 Table I, ligament)."><Real unit="Pa" start="400" min="0" max="1000000.0"/></ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="ligament.sigma_2" valueReference="176" causality="parameter" variability="fixed" initial="exact" description="Ligament fibre law: scale of the exponential part sigma_2 (Titze and Story 2002 Table I, ligament)."><Real unit="Pa" start="1393" min="0" max="10000000.0"/></ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="ligament.eps_1" valueReference="177" causality="parameter" variability="fixed" initial="exact" description="Ligament fibre law: strain of zero stress eps_1 (Titze and Story 2002 Table I, ligament)."><Real unit="1" start="-0.5" min="-0.99" max="-0.01"/></ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="ligament.eps_2" valueReference="178" causality="parameter" variability="fixed" initial="exact" description="Ligament fibre law: strain where the exponential part begins eps_2 (Titze and Story 2002 Table I, ligament)."><Real unit="1" start="0.0" min="-0.99" max="1"/></ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="ligament.B_fibre" valueReference="179" causality="parameter" variability="fixed" initial="exact" description="Ligament fibre law: exponential strain constant B (Titze and Story 2002 Table I, ligament)."><Real unit="1" start="17" min="0" max="50"/></ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="body.sigma_0" valueReference="180" causality="parameter" variability="fixed" initial="exact" description="Body fibre law: stress at rest length sigma_0 (Titze and Story 2002 Table I, thyroarytenoid muscle (passive))."><Real unit="Pa" start="1000" min="0" max="1000000.0"/></ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="body.sigma_2" valueReference="181" causality="parameter" variability="fixed" initial="exact" description="Body fibre law: scale of the exponential part sigma_2 (Titze and Story 2002 Table I, thyroarytenoid muscle (passive))."><Real unit="Pa" start="1500" min="0" max="10000000.0"/></ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="body.eps_1" valueReference="182" causality="parameter" variability="fixed" initial="exact" description="Body fibre law: strain of zero stress eps_1 (Titze and Story 2002 Table I, thyroarytenoid muscle (passive))."><Real unit="1" start="-0.5" min="-0.99" max="-0.01"/></ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="body.eps_2" valueReference="183" causality="parameter" variability="fixed" initial="exact" description="Body fibre law: strain where the exponential part begins eps_2 (Titze and Story 2002 Table I, thyroarytenoid muscle (passive))."><Real unit="1" start="-0.05" min="-0.99" max="1"/></ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="body.B_fibre" valueReference="184" causality="parameter" variability="fixed" initial="exact" description="Body fibre law: exponential strain constant B (Titze and Story 2002 Table I, thyroarytenoid muscle (passive))."><Real unit="1" start="6.5" min="0" max="50"/></ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="body.activation" valueReference="185" causality="parameter" variability="fixed" initial="exact" description="Thyroarytenoid activation a_TA: adds the active fibre stress a 105 kPa max(0, 1 - 1.07 (eps - 0.4)^2) to the body (Titze and Story 2002 eq. 8)."><Real unit="1" start="0.01" min="0" max="1"/></ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="elongation" valueReference="160" causality="parameter" variability="fixed" initial="exact" description="Longitudinal strain of the folds relative to fold_length (posture): sets the fibre stress of each layer through its law and the length L0 (1 + elongation) = 1.54 cm at the default, calibrated (README, Calibration)."><Real unit="1" start="-0.04" min="-0.4" max="0.6"/></ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="dynamic_tension" valueReference="161" causality="parameter" variability="fixed" initial="exact" description="Let the fibre stress grow with the fold&#x27;s own deformation (the averaged Green strain of each fibre; Titze 1989): makes pitch rise with amplitude and pressure."><Boolean start="true"/></ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="contact_stiffness" valueReference="162" causality="parameter" variability="fixed" initial="exact" description="Penalty stiffness of fold-fold contact per unit area, solved implicitly in each step (README, Contact)."><Real unit="Pa/m" start="100000000.0" min="100000.0" max="100000000000.0"/></ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="rest_gap" valueReference="163" causality="parameter" variability="fixed" initial="exact" description="Prephonatory glottal gap at the folds' closest approach (PARAMETERS.md: +0.01 cm); negative: the folds are pressed together (adduction, medial compression); default -0.12 mm, calibrated (README, Calibration)."><Real unit="m" start="-0.00012" min="-0.001" max="0.002"/></ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="n_slices" valueReference="164" causality="parameter" variability="fixed" initial="exact" description="Number of coronal slices along the fold length for the glottal flow and contact (even; the pair of slices at z and L - z is solved once)."><Integer start="16" min="2" max="128"/></ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wave_ports" valueReference="190" causality="parameter" variability="fixed" initial="exact" description="Couple through pressure waves (wave_sub_in, wave_supra_in) instead of pressures: the flow of every internal step is solved with both port impedances Z = rho c / A (transmission-line coupling, COUPLING.md). False: p_sub and p_supra drive the glottis."><Boolean start="false"/></ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="A_sub" valueReference="191" causality="parameter" variability="fixed" initial="exact" description="Area of the subglottal tube section that meets the glottis (Lungs.fmu A_glottal_end; default: the first section of the Story subglottal tract, 0.31 cm2)."><Real unit="m2" start="3.13137e-05" min="1e-07" max="0.01"/></ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="A_supra" valueReference="192" causality="parameter" variability="fixed" initial="exact" description="Area of the vocal-tract section that meets the glottis (VocalTract.fmu A_glottal_end; default: the first section of Story et al. 1996 /a/, 0.45 cm2)."><Real unit="m2" start="4.5e-05" min="1e-07" max="0.01"/></ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="c_air" valueReference="193" causality="parameter" variability="fixed" initial="exact" description="Speed of sound in the airways at body temperature (Story 1995; LeTalker: 350 m/s), for the port impedances rho_air c_air / A."><Real unit="m/s" start="350" min="100" max="1000"/></ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="reduction" valueReference="195" causality="parameter" variability="fixed" initial="exact" description="Fold dynamics: 0 = full-order Newmark on every FE DOF; 1 = reduced (modal truncation augmentation: the n_modes lowest modes of K phi = omega^2 M phi plus the static responses K^-1 e to unit loads on the medial (x, y) DOFs, diagonalised; statically exact for the flow and contact loads; Dickens, Nakagawa and Wittbrodt 1997). Each coordinate is stepped by the same Newmark rule, so a complete basis repeats the full-order step."><Integer start="0" min="0" max="1"/></ScalarVariable>
    <ScalarVariable name="n_modes" valueReference="196" causality="parameter" variability="fixed" initial="exact" description="Reduced fold (reduction = 1): the number of lowest free-vibration modes kept before the medial static responses are added (README, Reduced folds, for the accuracy against the full-order fold)."><Integer start="40" min="1" max="5000"/></ScalarVariable>
    <ScalarVariable name="max_internal_steps" valueReference="194" causality="parameter" variability="fixed" initial="exact" description="The most internal Newmark steps one fmi2DoStep may take (a bound on the work of one call; at the default dt, 44100 steps are 1 s of model time and about 10 s of wall time). A step that needs more is refused up front with fmi2Discard (state kept; take smaller communication steps or raise this bound)."><Integer start="44100" min="1" max="100000000"/></ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="profile_file" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Three-layer profile JSON (see README); empty: the default profile in resources/. Relative paths are taken from the FMU resources folder."><String start=""/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
