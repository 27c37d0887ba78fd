"""The packaged FMU is what FMI tools expect: valid XML, all 44 functions, the archive layout."""
import ctypes
import zipfile

from fmpy import read_model_description
from fmpy.validation import validate_fmu

FMI2_FUNCTIONS = """GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment
EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString
SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize
SerializeFMUstate DeSerializeFMUstate GetDirectionalDerivative EnterEventMode NewDiscreteStates
EnterContinuousTimeMode CompletedIntegratorStep SetTime SetContinuousStates GetDerivatives GetEventIndicators
GetContinuousStates GetNominalsOfContinuousStates SetRealInputDerivatives GetRealOutputDerivatives DoStep
CancelStep GetStatus GetRealStatus GetIntegerStatus GetBooleanStatus GetStringStatus""".split()


def test_validate_fmu_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_archive_layout(fmu_path):
    names = set(zipfile.ZipFile(fmu_path).namelist())
    assert {'modelDescription.xml', 'binaries/linux64/VocalFold.so', 'documentation/index.html',
            'resources/default_profile.json'} <= names


def test_all_44_functions_are_exported(fmu_path, tmp_path):
    assert len(FMI2_FUNCTIONS) == 44
    zipfile.ZipFile(fmu_path).extract('binaries/linux64/VocalFold.so', tmp_path)
    lib = ctypes.CDLL(str(tmp_path / 'binaries/linux64/VocalFold.so'))
    missing = [f for f in FMI2_FUNCTIONS if not hasattr(lib, 'fmi2' + f)]
    assert missing == []
    lib.fmi2GetVersion.restype = ctypes.c_char_p
    lib.fmi2GetTypesPlatform.restype = ctypes.c_char_p
    assert lib.fmi2GetVersion() == b'2.0' and lib.fmi2GetTypesPlatform() == b'default'


def test_every_variable_has_a_unit_or_is_dimensionless_and_a_description(fmu_path):
    md = read_model_description(fmu_path)
    for v in md.modelVariables:
        assert v.description, v.name
        if v.type == 'Real':
            assert v.unit, v.name
