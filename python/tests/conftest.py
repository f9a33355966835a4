# Shared fixtures of the Python module's tests: the command line and the
# source tree, from the environment ctest sets (tests/python/CMakeLists.txt).
import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    binary = os.environ.get("ACTSEE_BINARY")
    if not binary:
        pytest.fail("ACTSEE_BINARY is not set (run through ctest)")

    def run(*args, expect=0):
        r = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        assert r.returncode == expect, (args, r.returncode, r.stderr)
        return r

    run.json = lambda *args: json.loads(run(*args).stdout)
    return run


@pytest.fixture(scope="session")
def source_dir():
    return os.environ.get("ACTSEE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture(scope="session")
def scenario(source_dir):
    return lambda n: os.path.join(source_dir, "scenarios", f"case{n}.yaml")
