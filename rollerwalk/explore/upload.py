"""Your own trial in the explorer: an uploaded file fitted exactly as ``rollerwalk fit FILE``.

The page's inputs become that command's arguments (:func:`fit_arguments`); the uploaded bytes
are written to a private temporary file (:func:`private_copy`: a folder only this user can
read, removed after the fit); :func:`fit_upload` runs in a worker process (:mod:`.work`): it
reads the file with the command's loader and fits it with
:func:`rollerwalk.data.fit.fit`, the command's own options, reporting the loader's notes and
the fit's progress bars as it goes.  Its :class:`FitView` carries what ``fit FILE --json``
prints, byte for byte.  Units: SI, forces in body weights.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import json
import math
import os
import re
import shutil
import sys
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path

from ..model.declarations import INPUTS as DECLARED
from ..model.parameters import ParameterError
from .view import parse_number

#: The file types the loader reads (a force table may be any text).
ACCEPT = ".c3d,.mot,.sto,.csv,.txt,.tsv,.dat"
#: The upload's inputs: name -> (label, unit, default text); blank mass / speed: the file's.
FIELDS = {
    key: (label, DECLARED[key].unit, default)
    for key, label, default in (
        ("mass", "body mass", ""),
        ("speed", "speed", ""),
        ("height", "leg length H", f"{DECLARED['height'].default:g}"),
    )
}
#: A fit's progress bar: "desc: NN%" (tqdm's, on the worker's stderr).
_BAR = re.compile(r"([A-Za-z][A-Za-z ]*?):\s*(\d+)%")
_OPTION = re.compile(r"--(mass|speed|height)\b")


def page_words(text: str) -> str:
    """A loader's or the command's message with its options named as the page's fields
    ("give --mass (kg)" -> "give body mass (kg)")."""
    return _OPTION.sub(lambda match: FIELDS[match[1]][0], text)


def fit_arguments(name: str, texts: dict) -> list[str]:
    """The ``rollerwalk fit`` arguments of an upload named ``name`` with the page's ``texts``
    (FIELDS names; mass and speed may be blank); ParameterError names the field."""
    from ..cli.fit import build_parser, check_options

    argv = [name]
    for key, (label, unit, _default) in FIELDS.items():
        text = str(texts.get(key, "")).strip()
        if not text:
            if key == "height":
                raise ParameterError(f"{label} is empty (give it in {unit})")
            continue
        value = parse_number(label, text)
        if not (0 < value < math.inf):
            raise ParameterError(f"{label} must be a number > 0 {unit}, got {text!r}")
        argv += [f"--{key}", text]
    try:
        check_options(build_parser().parse_args(argv))
    except ParameterError as error:  # the grid's check: only H is the page's to set
        text = str(error).replace("--radius/--height/--grid:", f"{FIELDS['height'][0]}:")
        raise ParameterError(page_words(text)) from None
    return argv


def upload_name(filename) -> str:
    """The uploaded file's own name (no folders; a name the loader can read the type of)."""
    name = Path(str(filename or "").replace("\\", "/")).name.strip()
    if not name:
        raise ParameterError("the upload has no file name")
    if name[0] in ".-":
        raise ParameterError(f"the file name {name!r} starts with {name[0]!r}: rename it")
    return name


@contextlib.contextmanager
def private_copy(name: str, content: bytes):
    """The bytes as ``name`` in a new folder only this user can read (mode 0700, the file
    0600), removed with the folder on leaving."""
    folder = tempfile.mkdtemp(prefix="rollerwalk-upload-")
    try:
        path = os.path.join(folder, name)
        descriptor = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(descriptor, "wb") as out:
            out.write(content)
        yield path
    finally:
        shutil.rmtree(folder, ignore_errors=True)


@dataclass
class FitView:
    """One upload's fit: ``json`` is what ``rollerwalk fit FILE --json`` prints (with its
    newline), ``result`` its content, ``curves`` the data's mean and SD and the model's
    forces over % stance (BW)."""

    json: str
    result: dict
    curves: dict


class _Bars(io.TextIOBase):
    """A stderr that reads the fit's progress bars as ``progress("stage", desc, percent)``."""

    def __init__(self, progress):
        self._progress = progress

    def write(self, text):
        for desc, percent in _BAR.findall(text):
            self._progress("stage", desc, int(percent))
        return len(text)


def fit_upload(path: str, argv: list[str], progress=None) -> FitView:
    """Fit the file at ``path`` as ``rollerwalk fit ARGV --json`` fits ``ARGV[0]`` (the
    upload's name): the command's loader and options, on this process only (a worker cannot
    fork).  ``progress`` gets ("notes", loader notes) once the file is read, then ("stage",
    desc, percent) from the fit's progress bars.  Raises the loader's DataError (naming the
    upload, not ``path``) and the fit's FitError."""
    from tqdm import tqdm

    from ..cli.fit import _fit_options, build_parser, fit_json
    from ..data.fit import fit
    from ..data.inputs import DataError
    from ..data.loader import load

    report = progress or (lambda *values: None)
    args = build_parser().parse_args(argv)
    try:
        data = load(path, args.mass, args.speed, args.forward)
    except DataError as error:
        raise DataError(page_words(str(error).replace(path, args.file))) from None
    data = dataclasses.replace(
        data,
        source=args.file,
        notes=tuple(note.replace(path, args.file) for note in data.notes),
    )
    report("notes", list(data.notes))
    # the bars' lock: a thread lock, not tqdm's default semaphore, which a cancelled
    # (killed) worker would leak
    tqdm.set_lock(threading.RLock())
    stderr, sys.stderr = sys.stderr, _Bars(report)
    try:
        result = fit(data, **{**_fit_options(args), "workers": 1}, progress=True)
    finally:
        sys.stderr = stderr
    text = fit_json(result)
    measured = ("percent", "fx_mean", "fx_sd", "fy_mean", "fy_sd")
    curves = {key: getattr(data, key) for key in measured}
    curves |= {key: getattr(result, key) for key in ("fx_model", "fy_model")}
    return FitView(text + "\n", json.loads(text), curves)
