import os
import shutil

import pytest

FIXTURES = os.path.join(os.path.dirname(__file__), "fixtures")


@pytest.fixture
def results_dir(tmp_path):
    """A copy of the fixture results folder, so a test may break it."""
    d = tmp_path / "results"
    shutil.copytree(FIXTURES, d)
    return str(d)


@pytest.fixture
def res(results_dir):
    from analysis.load import Results
    return Results(results_dir)
