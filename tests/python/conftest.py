"""Shared helpers of the pytest suite: the CLI binary and a small, fast wet scenario."""
import os
import subprocess

import pytest

BINARY = os.environ.get("PENDULAR_BINARY", "build/apps/pendular/pendular")

# 150 spheres, closed-form bridges, a short shear: a whole run takes seconds.
SMALL = {
    "sample.spheres": 150,
    "protocol.final_axial_strain": 0.006,
    "capillary.mode": "suction",
    "capillary.model": "rabinovich",
    "output.fabric_strains": [],
}


def set_args(values):
    """--set arguments for a dict of keys (strings quoted as TOML)."""
    out = []
    for k, v in values.items():
        if isinstance(v, str):
            v = '"%s"' % v
        elif isinstance(v, list):
            v = "[" + ", ".join(str(x) for x in v) + "]"
        out += ["--set", "%s=%s" % (k, v)]
    return out


def cli(*args, **kw):
    """Runs the CLI; returns the CompletedProcess (text output)."""
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, **kw)


@pytest.fixture(autouse=True)
def own_table_cache(tmp_path_factory, monkeypatch):
    """Each test gets an empty bridge-table cache of its own (the module and the CLI children
    read PENDULAR_CACHE_DIR): nothing depends on tables in $HOME or left by another test."""
    monkeypatch.setenv("PENDULAR_CACHE_DIR", str(tmp_path_factory.mktemp("table-cache")))


@pytest.fixture
def binary():
    return BINARY
