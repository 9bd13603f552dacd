"""Coverage-guided fuzz target (atheris) for the geometry-file loader, hexapod.geometry_io.

The bytes are written to a file and loaded with ``load_geometry`` (TOML decoding, validation of
every field, then the C++ constructor). Contract:

- the loader returns a GeometryFile whose ``build()`` gives a StewartPlatform or GuidewayHexapod,
  and which survives ``save_geometry`` -> ``load_geometry`` unchanged; or
- it raises ``GeometryFileError`` (a ``hexapod.HexapodError``, a ``ValueError``) whose message
  starts with the file name and says something after it;
- never any other exception, never a hang (atheris' -timeout reports one).

Run (docs/reliability.md): PYTHONPATH=python python fuzz/python/fuzz_geometry_file.py \
    -atheris_runs=... | -max_total_time=60 -seed=1 /tmp/corpus fuzz/corpus/geometry_file
"""
import os
import sys
import tempfile

import atheris

with atheris.instrument_imports(include=["hexapod", "tomllib"]):
    import tomllib  # noqa: F401  (instrumented: the decoder's branches guide the fuzzer too)

    import hexapod
    from hexapod.geometry_io import GeometryFileError, load_geometry, save_geometry

_DIR = tempfile.mkdtemp(prefix="hexapod-fuzz-geometry-")
_PATH = os.path.join(_DIR, "geometry.toml")
_AGAIN = os.path.join(_DIR, "again.toml")


def test_one_input(data: bytes) -> None:
    with open(_PATH, "wb") as f:
        f.write(data)
    try:
        spec = load_geometry(_PATH)
    except GeometryFileError as error:
        message = str(error)
        assert isinstance(error, hexapod.HexapodError) and isinstance(error, ValueError)
        assert message.startswith(_PATH + ": ") and len(message) > len(_PATH) + 2, message
        return
    model = spec.build()
    assert isinstance(model, (hexapod.StewartPlatform, hexapod.GuidewayHexapod)), type(model)
    save_geometry(spec, _AGAIN)  # what was accepted is written back and read back exactly
    again = load_geometry(_AGAIN)
    assert again == spec, (spec, again)


def main() -> None:
    # atheris' own libFuzzer even when scripts/fuzz.sh preloads it before the sanitizer runtimes
    # (auto-detection would then pick the copy without libFuzzer and split atheris' state in two).
    atheris.Setup(sys.argv, test_one_input, internal_libfuzzer=True)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
