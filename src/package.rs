//! Packaging of the FMUs with the zip crate: modelDescription.xml,
//! binaries/linux64/<modelIdentifier>.so, resources/ and documentation/. One
//! shared library serves all three FMUs (fmi2Instantiate picks the model by the
//! GUID the importer passes), so each FMU carries a copy of it under its own
//! model identifier. It runs after the cdylib is built, so it cannot live in
//! build.rs.

use crate::acoustics::area::BUILT_IN;
use crate::geometry::{
    DEFAULT_PROFILE_JSON, LOWER_CONSTRICTION_PROFILE_JSON, PARABOLIC_PROFILE_JSON,
};
use crate::model_description::{self as md, lungs, vocal_tract, Causality, Variable};
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

pub struct PackageArgs {
    /// Folder the FMUs are written to.
    pub out_dir: PathBuf,
    /// The built shared library (target/release/libvocalfold.so).
    pub library: PathBuf,
}

/// What goes into one FMU besides the library.
pub struct FmuSpec {
    pub model_name: &'static str,
    pub identifier: &'static str,
    pub xml: &'static str,
    pub variables: &'static [Variable],
    pub summary: &'static str,
    pub resources: Vec<(String, &'static [u8])>,
}

/// The three FMUs built from this repository.
pub fn fmu_specs() -> Vec<FmuSpec> {
    let areas: Vec<(String, &'static [u8])> = BUILT_IN
        .iter()
        .map(|(name, csv, _)| (format!("resources/{name}.csv"), csv.as_bytes()))
        .collect();
    vec![
        FmuSpec {
            model_name: md::MODEL_NAME,
            identifier: md::MODEL_IDENTIFIER,
            xml: md::XML,
            variables: md::VARIABLES,
            summary: "A finite-element model of a pair of human vocal folds (three-layer, transversely isotropic \
                      2.5D sections, fibre prestress, implicit contact, Newmark time stepping) driven by \
                      quasi-steady Bernoulli airflow in coronal slices, after Greiss (2015); pressure or wave ports.",
            resources: vec![
                ("resources/default_profile.json".into(), DEFAULT_PROFILE_JSON.as_bytes()),
                ("resources/parabolic_profile.json".into(), PARABOLIC_PROFILE_JSON.as_bytes()),
                (
                    "resources/lower_constriction_profile.json".into(),
                    LOWER_CONSTRICTION_PROFILE_JSON.as_bytes(),
                ),
            ],
        },
        FmuSpec {
            model_name: vocal_tract::MODEL_NAME,
            identifier: vocal_tract::MODEL_IDENTIFIER,
            xml: vocal_tract::XML,
            variables: vocal_tract::VARIABLES,
            summary: "A Kelly-Lochbaum wave-reflection vocal tract with wall losses and lip radiation, MRI vowels \
                      (Story, Titze and Hoffman 1996), and a glottal-end wave port.",
            resources: areas.clone(),
        },
        FmuSpec {
            model_name: lungs::MODEL_NAME,
            identifier: lungs::MODEL_IDENTIFIER,
            xml: lungs::XML,
            variables: lungs::VARIABLES,
            summary: "The subglottal tract (trachea and main bronchi) as a wave-reflection tube driven by the lung \
                      pressure, with a glottal-end wave port.",
            resources: areas,
        },
    ]
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// documentation/index.html: the variable table, from the modelDescription.
pub fn documentation_html(spec: &FmuSpec) -> String {
    let mut rows = String::new();
    for v in spec.variables {
        let causality = match v.causality {
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Local => "local",
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(v.name),
            causality,
            v.ty,
            html_escape(v.unit),
            html_escape(v.start.unwrap_or("")),
            html_escape(v.description)
        ));
    }
    format!(
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>{name} FMU</title></head><body>\n\
         <h1>{name}</h1><p>{summary} FMI 2.0 Co-Simulation. SI units throughout.</p>\n\
         <table border=\"1\"><tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n\
         {rows}</table></body></html>\n",
        name = spec.model_name,
        summary = spec.summary,
    )
}

/// Writes one FMU to `out`.
pub fn write_fmu(
    spec: &FmuSpec,
    library: &[u8],
    out: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let tmp = out.with_extension("fmu.tmp");
    {
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&tmp)?);
        let opts =
            SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let docs = documentation_html(spec);
        let mut entries: Vec<(String, &[u8])> = vec![
            ("modelDescription.xml".into(), spec.xml.as_bytes()),
            (format!("binaries/linux64/{}.so", spec.identifier), library),
            ("documentation/index.html".into(), docs.as_bytes()),
        ];
        entries.extend(spec.resources.iter().map(|(n, d)| (n.clone(), *d)));
        for (name, data) in entries {
            zip.start_file(name, opts)?;
            zip.write_all(data)?;
        }
        zip.finish()?;
    }
    std::fs::rename(&tmp, out)?;
    Ok(())
}

/// Writes all FMUs into `a.out_dir`; returns their paths.
pub fn write_fmus(a: &PackageArgs) -> Result<Vec<PathBuf>, Box<dyn std::error::Error>> {
    let library = std::fs::read(&a.library).map_err(|e| {
        format!(
            "cannot read the shared library {}: {e} (run cargo build --release first)",
            a.library.display()
        )
    })?;
    let mut paths = Vec::new();
    for spec in fmu_specs() {
        let out = a.out_dir.join(format!("{}.fmu", spec.model_name));
        write_fmu(&spec, &library, &out)?;
        paths.push(out);
    }
    let ssp = a.out_dir.join("Voice.ssp");
    write_ssp(&paths, &ssp)?;
    paths.push(ssp);
    Ok(paths)
}

/// The glottal-end areas of the default tract (/ɑ/) and lungs, as the models
/// compute them (after their port-delay compensation).
fn default_port_areas() -> Result<(f64, f64), String> {
    use crate::acoustics::airway::{AirwayKind, AirwaySim};
    use crate::fmi2::model::FmuModel;
    let mut tract = AirwaySim::new(AirwayKind::Tract, None);
    let mut lungs_sim = AirwaySim::new(AirwayKind::Lungs, None);
    Ok((
        lungs_sim.get_real(lungs::vr::A_GLOTTAL_END)?,
        tract.get_real(vocal_tract::vr::A_GLOTTAL_END)?,
    ))
}

/// resources/Voice.ssv: the parameter set that couples the three FMUs through
/// wave ports (VocalFold's port areas from the default tract and lungs).
pub fn voice_ssv() -> Result<String, String> {
    let (a_sub, a_supra) = default_port_areas()?;
    Ok(format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="Voice">
  <ssv:Parameters>
    <ssv:Parameter name="VocalFold.wave_ports"><ssv:Boolean value="true"/></ssv:Parameter>
    <ssv:Parameter name="VocalFold.A_sub"><ssv:Real value="{a_sub:e}" unit="m2"/></ssv:Parameter>
    <ssv:Parameter name="VocalFold.A_supra"><ssv:Real value="{a_supra:e}" unit="m2"/></ssv:Parameter>
    <ssv:Parameter name="Lungs.p_lung"><ssv:Real value="800" unit="Pa"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#
    ))
}

/// SystemStructure.ssd: the glottis between the tract and the lungs, wave to wave.
pub fn voice_ssd() -> String {
    let connector = |name: &str, kind: &str| {
        format!(
            r#"          <ssd:Connector name="{name}" kind="{kind}"><ssc:Real/></ssd:Connector>"#
        )
    };
    let component = |name: &str, connectors: &[(&str, &str)]| {
        let c: Vec<String> = connectors.iter().map(|(n, k)| connector(n, k)).collect();
        format!(
            "      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{name}.fmu\">\n        <ssd:Connectors>\n{}\n        </ssd:Connectors>\n      </ssd:Component>",
            c.join("\n")
        )
    };
    let connection = |a: &str, ac: &str, b: &str, bc: &str| {
        format!(
            r#"      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>"#
        )
    };
    let components = [
        component(
            "VocalFold",
            &[
                ("wave_sub_in", "input"),
                ("wave_supra_in", "input"),
                ("wave_sub_out", "output"),
                ("wave_supra_out", "output"),
                ("Q", "output"),
                ("A_min", "output"),
                ("p_sub_glottis", "output"),
                ("p_supra_glottis", "output"),
            ],
        ),
        component(
            "VocalTract",
            &[
                ("wave_in", "input"),
                ("wave_out", "output"),
                ("p_rad", "output"),
                ("u_lips", "output"),
            ],
        ),
        component(
            "Lungs",
            &[
                ("wave_in", "input"),
                ("wave_out", "output"),
                ("p_glottal_end", "output"),
            ],
        ),
    ];
    let connections = [
        connection("VocalFold", "wave_supra_out", "VocalTract", "wave_in"),
        connection("VocalTract", "wave_out", "VocalFold", "wave_supra_in"),
        connection("VocalFold", "wave_sub_out", "Lungs", "wave_in"),
        connection("Lungs", "wave_out", "VocalFold", "wave_sub_in"),
    ];
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="Voice">
  <ssd:System name="Voice" description="VocalFold between the Lungs and the VocalTract, coupled through pressure waves (transmission-line coupling; README, Coupling). A Jacobi master delays each link by one step, which the tubes take out of their own first sections (port_delay = 1).">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="resources/Voice.ssv"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
{}
    </ssd:Elements>
    <ssd:Connections>
{}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"#,
        components.join("\n"),
        connections.join("\n")
    )
}

/// fmus/Voice.ssp: the SSD, its parameter set and the three FMUs.
pub fn write_ssp(fmus: &[PathBuf], out: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let tmp = out.with_extension("ssp.tmp");
    {
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&tmp)?);
        let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
        zip.start_file("SystemStructure.ssd", opts)?;
        zip.write_all(voice_ssd().as_bytes())?;
        zip.start_file("resources/Voice.ssv", opts)?;
        zip.write_all(voice_ssv()?.as_bytes())?;
        for f in fmus {
            let name = f
                .file_name()
                .and_then(|n| n.to_str())
                .ok_or("FMU path without a name")?;
            zip.start_file(format!("resources/{name}"), opts)?;
            zip.write_all(&std::fs::read(f)?)?;
        }
        zip.finish()?;
    }
    std::fs::rename(&tmp, out)?;
    Ok(())
}
