"""Named parameter sets of VocalFold.fmu, as start values (SI units): what to pass to
fmpy.simulate_fmu(..., start_values=...) or, through `cli_settings`, to `vocalfold
simulate --set`. Each value's source is in README, Calibration ("A source on the fold's
low modes")."""
import os

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))

# The fold phonating on its lateral and rotational modes, synchronized by the flow: the
# closest approach in the lower quarter of the medial surface (the profile ships in the
# FMU's resources), the layers' moduli inside their published ranges (cover E_p 1-5 kPa;
# ligament and body E_p 2-8 kPa; G_z 1-40 kPa), the rest gap of PARAMETERS.md (0.1 mm)
# and Rayleigh damping with a damping ratio of 0.058 at 140 Hz (PARAMETERS.md's target
# 0.05-0.1; a = 10 1/s as Hunter, Titze & Alipour 2004).
LOWER_CONSTRICTION = {
    'profile_file': 'lower_constriction_profile.json',
    'cover.E_p': 3900.0,
    'ligament.E_p': 6500.0,
    'body.E_p': 2200.0,
    'cover.G_z': 6000.0,
    'ligament.G_z': 5000.0,
    'body.G_z': 11000.0,
    'rest_gap': 1e-4,
    'rayleigh_alpha': 10.0,
    'rayleigh_beta': 1.2e-4,
}


def cli_settings(preset):
    """The preset as `--set NAME=VALUE` arguments of the CLI, its profile found in the
    source tree (the FMU finds it in its resources folder)."""
    args = []
    for name, value in preset.items():
        if name == 'profile_file':
            value = os.path.join(ROOT, 'src', 'resources', value)
        args += ['--set', f'{name}={value}']
    return args
