"""Where the tests find the module's companions: the sodasumo binary (SODASUMO_CLI),
the project's models and the real ones (SODA_SHARED_MODELS, else the CMake default)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SODASUMO_CLI", str(ROOT / "build" / "dev" / "cli" / "sodasumo"))
    if not os.path.exists(path):
        pytest.skip(f"no sodasumo binary at {path}")
    return path


@pytest.fixture(scope="session")
def project_models():
    return pathlib.Path(os.environ.get("SODA_PROJECT_MODELS", str(ROOT / "models")))


@pytest.fixture(scope="session")
def shared_models():
    path = pathlib.Path(os.environ.get("SODA_SHARED_MODELS") or os.environ.get(
        "SODA_SHARED_MODELS_DEFAULT", str(ROOT.parent / "shared" / "models")))
    if not (path / "daintywalker.xml").exists():
        pytest.skip(f"no real models at {path}")
    return path
