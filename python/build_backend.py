"""The PEP 517 build backend of `python3 -m pip install .` (pyproject.toml).

It configures the project with CMake for the interpreter that runs it, builds only the
`dvpsim` module target, and packs the module into a wheel (PEP 427) with the metadata
of pyproject.toml (PEP 621) and the version of CMakeLists.txt. Only the standard library
is used, so pip's isolated build environment needs nothing from an index.

config_settings (pip: --config-settings KEY=VALUE):
  build-dir  the CMake build folder (default: build/pip-<interpreter tag> in the source tree);
             an existing, configured folder is reused as it is
  jobs       parallel build jobs (default: all cores)
"""

import base64
import hashlib
import os
import re
import subprocess
import sys
import sysconfig
import tomllib
import zipfile
from pathlib import Path

SOURCE = Path(__file__).resolve().parent.parent


def _project():
    with open(SOURCE / "pyproject.toml", "rb") as f:
        project = tomllib.load(f)["project"]
    cmake = (SOURCE / "CMakeLists.txt").read_text(encoding="utf-8")
    version = re.search(r"project\(\s*dvpsim\s+VERSION\s+([0-9.]+)", cmake)
    if not version:
        raise RuntimeError("CMakeLists.txt: no project(dvpsim VERSION ...)")
    project["version"] = version.group(1)
    return project


def _tag():
    interpreter = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = re.sub(r"[-.]", "_", sysconfig.get_platform())
    return interpreter, interpreter, platform


def _metadata(project):
    lines = [
        "Metadata-Version: 2.1",
        f"Name: {project['name']}",
        f"Version: {project['version']}",
        f"Summary: {project.get('description', '')}",
        f"Requires-Python: {project.get('requires-python', '')}",
    ]
    readme = project.get("readme")
    body = ""
    if readme:
        lines.append("Description-Content-Type: text/markdown")
        body = "\n" + (SOURCE / readme).read_text(encoding="utf-8")
    return "\n".join(lines) + "\n" + body


def _build_module(config_settings):
    settings = config_settings or {}
    interpreter = _tag()[0]
    build = Path(settings.get("build-dir") or SOURCE / "build" / f"pip-{interpreter}").resolve()
    if not (build / "CMakeCache.txt").exists():
        subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython3_EXECUTABLE={sys.executable}"], check=True, stdout=sys.stderr)
    jobs = str(settings.get("jobs") or os.cpu_count() or 1)
    subprocess.run(["cmake", "--build", str(build), "--target", "dvpsim", "-j", jobs], check=True,
                   stdout=sys.stderr)
    suffix = sysconfig.get_config_var("EXT_SUFFIX")
    module = build / "python" / f"dvpsim{suffix}"
    if not module.exists():
        raise RuntimeError(f"{build}: the build made no {module.name} (configured for another Python?)")
    return module


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def get_requires_for_build_wheel(config_settings=None):
    return []


def _dist_info(project):
    """The wheel's .dist-info folder name and its METADATA and WHEEL files."""
    tag = "-".join(_tag())
    name = f"{project['name']}-{project['version']}.dist-info"
    return name, {
        "METADATA": _metadata(project).encode(),
        "WHEEL": (f"Wheel-Version: 1.0\nGenerator: dvpsim build_backend\n"
                  f"Root-Is-Purelib: false\nTag: {tag}\n").encode(),
    }


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    """The metadata without building: pip asks for it before the wheel."""
    name, files = _dist_info(_project())
    folder = Path(metadata_directory) / name
    folder.mkdir(parents=True, exist_ok=True)
    for file, data in files.items():
        (folder / file).write_bytes(data)
    return name


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    project = _project()
    module = _build_module(config_settings)
    tag = "-".join(_tag())
    dist_info, meta = _dist_info(project)
    files = {module.name: module.read_bytes()}
    files.update({f"{dist_info}/{file}": data for file, data in meta.items()})
    record = [_record_line(name, data) for name, data in files.items()] + [f"{dist_info}/RECORD,,"]
    files[f"{dist_info}/RECORD"] = ("\n".join(record) + "\n").encode()
    wheel = f"{project['name']}-{project['version']}-{tag}.whl"
    partial = Path(wheel_directory) / (wheel + ".part")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files.items():
            z.writestr(zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0)), data,
                       compress_type=zipfile.ZIP_DEFLATED)
    os.replace(partial, Path(wheel_directory) / wheel)
    return wheel
