"""Measured human walking: per-limb ground reactions over % stance, ensemble mean +- SD.

Three sources, one result type (:class:`GaitData`, forces in body weights, fore-aft positive
forward):

* C3D files with force plates (``rollerwalk[c3d]``, via ezc3d): stances are found from the
  foot-strike / foot-off events when the file has them (a stance is kept only when its plate's
  contact starts and ends with the foot's events and the other plate is unloaded while the
  other foot swings: the foot stood wholly on one plate), else by a force threshold.
* Whitespace or comma separated force tables (time, fore-aft force, vertical force, optional
  moment about the plate's transverse axis for the COP) with one foot at a time on the plate.
* The averaged CSV format of :meth:`GaitData.to_csv` for data that arrive already averaged.

COP excursions are measured in the belt frame (treadmill): lab COP + speed x time.
"""

from __future__ import annotations

import dataclasses
import io
import math
import re
import stat
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..generated.layout import PARAM_DEFAULTS, PARAM_NAMES
from .frames import FrameError, detect_frame

#: Vertical force above which a foot counts as on the plate, as a fraction of body weight.
CONTACT_THRESHOLD_BW = 0.05
#: Plausible stance durations (s); shorter or longer contact intervals are rejected.
STANCE_RANGE_S = (0.3, 1.6)
#: % stance grid of every ensemble (0, 1, ..., 100).
PERCENT = np.linspace(0.0, 100.0, 101)
#: How close (s) a plate's contact edges must be to the foot's strike / off events: 30 ms and
#: one frame of the 100 Hz marker clock the events are marked on (a Schreiber & Moissenet
#: foot-off lies 33 ms after its plate's 5 % BW edge).
EVENT_TOLERANCE_S = 0.04
#: Without foot events: a whole stance lasts within this share of the median contact, and no
#: other plate is loaded over this part of it (share of the contact: the other foot's swing).
DURATION_SHARE = 0.15
SINGLE_SUPPORT_MIDDLE = (0.3, 0.7)
#: Without foot events, a stride (between consecutive contacts on one plate) this far from the
#: median stride (share) is not one stride and gives no step time.
STRIDE_SHARE = 0.25
#: Gravity for body weight (N), the model's default (derive/layout.py).
G = dict(zip(PARAM_NAMES, PARAM_DEFAULTS))["g"]


class DataError(ValueError):
    """A file that cannot be used: the message names the problem."""


@dataclass
class GaitData:
    """Ensemble of one limb's stance ground reactions and the gait's spatio-temporal measures."""

    fx_mean: np.ndarray  # BW, forward positive, on PERCENT
    fx_sd: np.ndarray
    fy_mean: np.ndarray  # BW, up positive
    fy_sd: np.ndarray
    speed: float  # m/s
    cadence: float  # steps/s
    cadence_sd: float
    step_length: float  # m
    step_length_sd: float
    body_mass: float  # kg
    stance_time: float = math.nan
    stance_time_sd: float = math.nan
    cop_excursion: float = math.nan
    cop_excursion_sd: float = math.nan
    n_stances: int = 0
    source: str = ""
    percent: np.ndarray = field(default_factory=lambda: PERCENT.copy())
    #: what the loader assumed: frame, units, plates used, stances kept and why others were not
    notes: tuple[str, ...] = ()
    #: where the stances were cut (share of body weight): from the vertical force's rise
    #: through it to its fall through it (CONTACT_THRESHOLD_BW for plate data), 0 for
    #: touchdown to lift-off; the fit cuts the model's stance the same way
    contact_threshold_bw: float = 0.0
    #: the kept stances' curves (n, 101; BW) and the step times (s) behind the means, when the
    #: loader saw the stances (not for averaged curves): what the fit's bootstrap resamples
    fx_stances: np.ndarray | None = field(default=None, repr=False)
    fy_stances: np.ndarray | None = field(default=None, repr=False)
    step_times: np.ndarray | None = field(default=None, repr=False)
    #: the subject's leg length (m, hip to floor) the file states (a C3D's SUBJECT or
    #: PROCESSING group, an averaged CSV's header), NaN when it states none: the model's H
    #: when none is given (rollerwalk.data.subject)
    leg_length: float = math.nan

    def resampled(self, rng: np.random.Generator) -> GaitData:
        """A bootstrap replicate: the stances and the step times drawn with replacement, the
        means, SDs, cadence and step length rebuilt from them."""
        if self.fx_stances is None or self.step_times is None:
            raise ValueError(f"{self.source}: no per-stance curves to resample")
        stances = rng.integers(len(self.fx_stances), size=len(self.fx_stances))
        steps = rng.integers(len(self.step_times), size=len(self.step_times))
        return dataclasses.replace(
            self,
            **_summary(
                self.fx_stances[stances],
                self.fy_stances[stances],
                self.step_times[steps],
                self.speed,
            ),
        )

    def at_speed(self, speed: float) -> GaitData:
        """The same trial at another walking speed (m/s): cadence and the curves as measured,
        step lengths (speed x step time) scaled with the speed."""
        scale = speed / self.speed
        return dataclasses.replace(
            self,
            speed=speed,
            step_length=self.step_length * scale,
            step_length_sd=self.step_length_sd * scale,
        )

    def to_csv(self, path) -> None:
        """Write the documented averaged format (see :func:`load_averaged_csv`)."""
        meta = dict(
            speed=self.speed,
            cadence=self.cadence,
            cadence_sd=self.cadence_sd,
            step_length=self.step_length,
            step_length_sd=self.step_length_sd,
            body_mass=self.body_mass,
            stance_time=self.stance_time,
            stance_time_sd=self.stance_time_sd,
            cop_excursion=self.cop_excursion,
            cop_excursion_sd=self.cop_excursion_sd,
            n_stances=self.n_stances,
            contact_threshold_bw=self.contact_threshold_bw,
            leg_length=self.leg_length,
        )
        header = "\n".join(
            [CSV_MAGIC]
            + [f"# {k} = {float(v)!r}" for k, v in meta.items()]
            + [",".join(CSV_COLUMNS)]
        )
        np.savetxt(
            path,
            np.column_stack([self.percent, self.fx_mean, self.fx_sd, self.fy_mean, self.fy_sd]),
            delimiter=",",
            header=header,
            comments="",
            fmt="%.10g",
        )


CSV_MAGIC = "# rollerwalk gait data v1"
CSV_COLUMNS = ("percent_stance", "fx_mean_bw", "fx_sd_bw", "fy_mean_bw", "fy_sd_bw")
CSV_REQUIRED = ("speed", "cadence", "cadence_sd", "step_length", "step_length_sd")


def load_averaged_csv(path) -> GaitData:
    """Read the averaged format::

    # rollerwalk gait data v1
    # speed = 1.35            (m/s; also cadence, cadence_sd in steps/s, step_length,
    # cadence = 1.83           step_length_sd in m; optional body_mass, stance_time,
    # ...                      stance_time_sd, cop_excursion, cop_excursion_sd, and
    #                          contact_threshold_bw: the BW share where the stances were
    #                          cut, default 0 = touchdown to lift-off; leg_length in m,
    #                          the model's H when no --height is given)
    percent_stance,fx_mean_bw,fx_sd_bw,fy_mean_bw,fy_sd_bw
    0,-0.01,0.02,0.05,0.03
    ...
    """
    path = Path(path)
    lines = _read_text(path).splitlines()
    if not lines or lines[0].strip() != CSV_MAGIC:
        raise DataError(f"{path}: not a rollerwalk gait CSV (first line must be '{CSV_MAGIC}')")
    meta, body = {}, []
    for line in lines[1:]:
        if line.startswith("#"):
            key, _, value = line[1:].partition("=")
            try:
                meta[key.strip()] = float(value)
            except ValueError:
                raise DataError(f"{path}: header line {line!r} is not 'key = number'") from None
        elif line.strip():
            body.append(line)
    missing = [k for k in CSV_REQUIRED if k not in meta]
    if missing:
        raise DataError(f"{path}: header lacks {', '.join(missing)}")
    if not body or body[0].split(",") != list(CSV_COLUMNS):
        raise DataError(f"{path}: column header must be {','.join(CSV_COLUMNS)}")
    try:
        table = np.array([[float(v) for v in row.split(",")] for row in body[1:]])
    except ValueError:
        raise DataError(f"{path}: a data row is not numeric") from None
    if table.ndim != 2 or table.shape[0] < 10 or table.shape[1] != 5:
        raise DataError(f"{path}: need at least 10 rows of 5 columns")
    _check_averaged(path, table, meta)
    if np.nanmax(table[:, 3]) > 5:
        raise DataError(
            f"{path}: vertical force peaks at {np.nanmax(table[:, 3]):.3g}: forces "
            "must be in body weights, not newtons"
        )
    percent = table[:, 0]

    def resample(y):
        return np.interp(PERCENT, percent, y)

    leg = meta.get("leg_length", math.nan)
    notes = (f"leg length {leg:g} m from the header (--height overrides)",)
    return GaitData(
        resample(table[:, 1]),
        resample(table[:, 2]),
        resample(table[:, 3]),
        resample(table[:, 4]),
        meta["speed"],
        meta["cadence"],
        meta["cadence_sd"],
        meta["step_length"],
        meta["step_length_sd"],
        meta.get("body_mass", math.nan),
        meta.get("stance_time", math.nan),
        meta.get("stance_time_sd", math.nan),
        meta.get("cop_excursion", math.nan),
        meta.get("cop_excursion_sd", math.nan),
        int(meta.get("n_stances", 0)),
        str(path),
        contact_threshold_bw=meta.get("contact_threshold_bw", 0.0),
        notes=notes if math.isfinite(leg) else (),
        leg_length=leg,
    )


def _check_averaged(path: Path, table: np.ndarray, meta: dict) -> None:
    """Refuse, in one line each, what would otherwise be fitted as garbled curves."""
    names = ("percent_stance", *CSV_COLUMNS[1:])
    for k, name in enumerate(names):
        if not np.all(np.isfinite(table[:, k])):
            raise DataError(f"{path}: column {name} has a value that is not a finite number")
    for key in ("speed", "cadence", "step_length"):  # the SDs may be nan: not measurable
        if not math.isfinite(meta[key]):
            raise DataError(f"{path}: header value {key} = {meta[key]} is not a finite number")
    mass, leg = meta.get("body_mass", math.nan), meta.get("leg_length", math.nan)
    if not (math.isnan(mass) or 0 < mass < math.inf):  # the search box scales with it
        raise DataError(
            f"{path}: header body_mass must be > 0 kg (or nan: not known), got {mass:g}"
        )
    low, high = LEG_LENGTH_RANGE
    if not (math.isnan(leg) or low < leg < high):  # the model's H, unless given
        raise DataError(
            f"{path}: header leg_length must lie in {low:g}-{high:g} m (or nan: not known), "
            f"got {leg:g}"
        )
    percent = table[:, 0]
    if np.any(np.diff(percent) <= 0):
        raise DataError(
            f"{path}: percent_stance must increase from row to row (rows out of order or repeated)"
        )
    if percent[0] < 0 or percent[-1] > 100:
        raise DataError(
            f"{path}: percent_stance must lie in 0-100, got {percent[0]:g}-{percent[-1]:g}"
        )
    if percent[-1] <= 1.0:
        raise DataError(
            f"{path}: percent_stance ends at {percent[-1]:g}: give percent (0-100), "
            "not a fraction (0-1)"
        )
    if np.any(table[:, 2] < 0) or np.any(table[:, 4] < 0):
        raise DataError(f"{path}: a standard deviation (fx_sd_bw or fy_sd_bw) is negative")
    for key in ("speed", "cadence", "step_length"):
        if meta[key] <= 0:
            raise DataError(f"{path}: header {key} must be > 0, got {meta[key]:g}")
    threshold = meta.get("contact_threshold_bw", 0.0)
    if not 0 <= threshold < 0.5:
        raise DataError(f"{path}: header contact_threshold_bw must be 0-0.5 BW, got {threshold:g}")
    for key in ("cadence_sd", "step_length_sd"):
        if meta[key] < 0 or meta[key] == math.inf:
            raise DataError(
                f"{path}: header {key} must be >= 0 and finite (or nan when not "
                f"measured), got {meta[key]:g}"
            )
    _check_fx_sign(path, percent, table[:, 1])


def _check_fx_sign(path, percent, fx) -> None:
    """Walking brakes first and propels last (forward positive): the reverse means a flipped
    forward axis."""
    early, late = percent <= 20, percent >= 80
    if early.any() and late.any() and fx[early].mean() > 0.01 and fx[late].mean() < -0.01:
        raise DataError(
            f"{path}: Fx is propulsive early in stance and braking late: the forward direction "
            "looks flipped (Fx must be positive in the direction of travel)"
        )


#: Largest input file read (bytes): a year of 1 kHz force data is far below this.
MAX_FILE_BYTES = 512 * 1024 * 1024


def regular_file(path: Path) -> Path:
    """``path`` if it is a regular file of a sane size, else one DataError line (a FIFO would
    block for ever, /dev/zero read until memory runs out)."""
    try:
        info = path.stat()
    except FileNotFoundError:
        raise DataError(f"{path}: no such file") from None
    except OSError as error:
        raise DataError(f"{path}: cannot read ({error.strerror})") from None
    if not stat.S_ISREG(info.st_mode):
        raise DataError(f"{path}: not a regular file")
    if info.st_size == 0:
        raise DataError(f"{path}: the file is empty")
    if info.st_size > MAX_FILE_BYTES:
        raise DataError(
            f"{path}: {info.st_size / 1e6:.0f} MB is larger than the "
            f"{MAX_FILE_BYTES / 1e6:.0f} MB one fit reads"
        )
    return path


def _read_text(path: Path) -> str:
    regular_file(path)
    try:
        return path.read_text()
    except (OSError, UnicodeDecodeError) as error:
        raise DataError(f"{path}: cannot read ({error})") from None


@dataclass
class _Trial:
    """Raw force data of one trial, forces in N, forward positive."""

    rate: float  # Hz
    forward: list[np.ndarray]  # per plate
    vertical: list[np.ndarray]
    cop_forward: list[np.ndarray | None]  # m, per plate (lab frame)
    events: list[tuple[float, str, str]]  # (time s, side, "strike" | "off")
    notes: tuple[str, ...] = ()  # what the loader assumed (frame, units)


def _contacts(vertical: np.ndarray, threshold: float, rate: float) -> list[tuple[int, int]]:
    """Sample ranges [a, b) where the plate is loaded above ``threshold``, complete on both ends."""
    on = vertical > threshold
    edges = np.flatnonzero(np.diff(on.astype(np.int8))) + 1
    starts = [e for e in edges if on[e]]
    ends = [e for e in edges if not on[e]]
    out = []
    for a in starts:
        later = [b for b in ends if b > a]
        if later:
            out.append((a, later[0]))
    return [(a, b) for a, b in out if STANCE_RANGE_S[0] <= (b - a) / rate <= STANCE_RANGE_S[1]]


def _clean_stances(
    trial: _Trial, threshold: float
) -> tuple[list[tuple[int, int, int]], dict[str, int], dict[int, list[tuple[int, int]]]]:
    """(plate, start, end) of stances wholly on one plate, the count of rejected contacts per
    reason, and every plate's contacts (for step times)."""
    rate = trial.rate
    plates = range(len(trial.vertical))
    contacts = {k: _contacts(trial.vertical[k], threshold, rate) for k in plates}
    if not trial.events:
        kept, rejected = _stances_without_events(trial, contacts, threshold)
        return kept, rejected, contacts
    strikes = sorted((t, s) for t, s, kind in trial.events if kind == "strike")
    offs = sorted((t, s) for t, s, kind in trial.events if kind == "off")
    kept, rejected = [], {}
    for t_strike, side in strikes:
        t_off = next((t for t, s in offs if s == side and t > t_strike), None)
        if t_off is None:
            continue
        match = [
            (k, a, b)
            for k in plates
            for a, b in contacts[k]
            if abs(a / rate - t_strike) <= EVENT_TOLERANCE_S
            and abs(b / rate - t_off) <= EVENT_TOLERANCE_S
        ]
        if len(match) != 1:
            _count(rejected, "did not match the foot events")
            continue
        k, a, b = match[0]
        other_off = next((t for t, s in offs if s != side and t_strike < t < t_off), None)
        other_strike = next((t for t, s in strikes if s != side and t_strike < t < t_off), None)
        if other_off is not None and other_strike is not None:
            margin = EVENT_TOLERANCE_S
            swing = slice(int((other_off + margin) * rate), int((other_strike - margin) * rate))
            if _other_plate_loaded(trial, k, swing, threshold):
                _count(rejected, "crossed onto another plate")
                continue
        kept.append((k, a, b))
    return kept, rejected, contacts


def _stances_without_events(trial: _Trial, contacts, threshold: float):
    """Without foot events a contact is one foot's whole stance when it lasts within
    DURATION_SHARE of the median contact (longer: two feet merged on one plate; shorter: a foot
    that stepped across plates) and, with several plates, no other plate carries load over the
    middle of it (SINGLE_SUPPORT_MIDDLE, where the other foot swings)."""
    every = [(k, a, b) for k in contacts for a, b in contacts[k]]
    if not every:
        return [], {}
    median = float(np.median([b - a for _, a, b in every]))
    kept, rejected = [], {}
    for k, a, b in every:
        if abs((b - a) - median) > DURATION_SHARE * median:
            _count(rejected, "lasted unlike a stance (feet merged on a plate or split across)")
            continue
        lo, hi = SINGLE_SUPPORT_MIDDLE
        middle = slice(a + int(lo * (b - a)), a + int(hi * (b - a)))
        if _other_plate_loaded(trial, k, middle, threshold):
            _count(rejected, "crossed onto another plate")
            continue
        kept.append((k, a, b))
    return kept, rejected


def _other_plate_loaded(trial: _Trial, plate: int, samples: slice, threshold: float) -> bool:
    return any(
        np.max(v[samples], initial=0.0) > threshold
        for j, v in enumerate(trial.vertical)
        if j != plate
    )


def _count(counts: dict[str, int], reason: str) -> None:
    counts[reason] = counts.get(reason, 0) + 1


def ensemble(trial: _Trial, body_mass: float, speed: float, source: str) -> GaitData:
    """Normalise clean stances to body weight and % stance; mean +- SD; gait measures."""
    weight = body_mass * G
    peak = max(float(np.max(v)) for v in trial.vertical)
    if not 0.5 * weight < peak < 4.0 * weight:
        raise DataError(
            f"{source}: peak vertical force {peak:.4g} is not 0.5-4 body weights of "
            f"{weight:.4g} N: wrong units, wrong body mass, or an empty plate"
        )
    stances, rejected, contacts = _clean_stances(trial, CONTACT_THRESHOLD_BW * weight)
    why = "; ".join(f"{n} {reason}" for reason, n in rejected.items())
    if not stances:
        raise DataError(f"{source}: no usable stance found ({why or 'no plate contact'})")
    fx, fy, durations, cop = [], [], [], []
    for k, a, b in stances:
        first, last = _cut(trial.vertical[k], a, b, CONTACT_THRESHOLD_BW * weight)
        at = first + PERCENT / 100.0 * (last - first)  # fractional samples
        near = slice(max(a - 1, 0), b + 1)  # the contact and its neighbours
        samples = np.arange(len(trial.vertical[k]))[near]
        fx.append(np.interp(at, samples, trial.forward[k][near]) / weight)
        fy.append(np.interp(at, samples, trial.vertical[k][near]) / weight)
        durations.append((last - first) / trial.rate)
        t = np.arange(a, b) / trial.rate
        if trial.cop_forward[k] is not None:
            loaded = trial.vertical[k][a:b] > 0.2 * weight
            belt = trial.cop_forward[k][a:b][loaded] + speed * t[loaded]
            cop.append(float(belt[-1] - belt[0]))
    fx, fy = np.array(fx), np.array(fy)
    step_times = _step_times(trial, contacts)
    if len(step_times) < 1:
        raise DataError(
            f"{source}: cannot estimate cadence (need two consecutive foot strikes "
            "or two stances on one plate)"
        )
    used = sorted({k + 1 for k, _, _ in stances})
    notes = (
        *trial.notes,
        f"plates used: {', '.join(map(str, used))} of {len(trial.vertical)}",
        f"{len(stances)} stances kept" + (f", rejected: {why}" if why else ""),
    )
    return GaitData(
        **_summary(fx, fy, step_times, speed),
        body_mass=body_mass,
        stance_time=float(np.mean(durations)),
        stance_time_sd=_sd(durations),
        cop_excursion=float(np.mean(cop)) if cop else math.nan,
        cop_excursion_sd=_sd(cop) if cop else math.nan,
        n_stances=len(stances),
        source=source,
        notes=notes,
        contact_threshold_bw=CONTACT_THRESHOLD_BW,
        fx_stances=fx,
        fy_stances=fy,
        step_times=step_times,
    )


def _cut(vertical: np.ndarray, a: int, b: int, threshold: float) -> tuple[float, float]:
    """The contact [a, b) (samples above ``threshold``) cut where the vertical force crosses
    the threshold, linearly interpolated between samples (fractional sample indices; the
    contact's own first and last samples where the recording starts or ends loaded)."""
    first, last = float(a), float(b - 1)
    if a > 0:
        first = a - (vertical[a] - threshold) / (vertical[a] - vertical[a - 1])
    if b < len(vertical):
        last = b - 1 + (vertical[b - 1] - threshold) / (vertical[b - 1] - vertical[b])
    return first, last


def _summary(fx: np.ndarray, fy: np.ndarray, step_times: np.ndarray, speed: float) -> dict:
    """Mean +- SD of per-stance curves (n, 101) and cadence / step length from step times."""
    return dict(
        fx_mean=fx.mean(0),
        fx_sd=fx.std(0, ddof=1) if len(fx) > 1 else np.zeros(fx.shape[1]),
        fy_mean=fy.mean(0),
        fy_sd=fy.std(0, ddof=1) if len(fy) > 1 else np.zeros(fy.shape[1]),
        speed=speed,
        cadence=float((1.0 / step_times).mean()),
        cadence_sd=_sd(1.0 / step_times),
        step_length=float(speed * step_times.mean()),
        step_length_sd=_sd(speed * step_times),
    )


def _sd(values) -> float:
    return float(np.std(values, ddof=1)) if len(values) > 1 else math.nan


def _step_times(trial: _Trial, contacts) -> np.ndarray:
    """Step times (s): between alternating foot strikes, or half the time between consecutive
    contacts on one plate (one foot's stride), strides unlike the median one (a contact missed
    or merged) left out."""
    strikes = sorted(t for t, _, kind in trial.events if kind == "strike")
    if len(strikes) >= 2:
        return np.diff(strikes)
    halves = np.concatenate(
        [np.diff([a for a, _ in contacts[k]]) / (2.0 * trial.rate) for k in contacts] + [[]]
    )
    if halves.size == 0:
        return halves
    return halves[np.abs(halves - np.median(halves)) <= STRIDE_SHARE * np.median(halves)]


def load_c3d(
    path, body_mass: float | None = None, speed: float | None = None, forward: str | None = None
) -> GaitData:
    """C3D with force plates (types 2/3/4, through ezc3d's platform API): up and forward are
    read from the forces (rollerwalk.data.frames) unless ``forward`` (``+x``, ``-y``, ...) is
    given; forces in N or kN, positions in mm or m as the file declares."""
    try:
        import ezc3d
    except ImportError:
        raise DataError("reading C3D needs the c3d extra: pip install 'rollerwalk[c3d]'") from None
    path = regular_file(Path(path))
    try:
        c3d = ezc3d.c3d(str(path), extract_forceplat_data=True)
    except Exception as error:  # ezc3d raises bare exceptions for corrupt files
        raise DataError(f"{path}: not a readable C3D file ({error})") from None
    plates = c3d["data"].get("platform", [])
    if not plates:
        raise DataError(f"{path}: the file has no force plates")
    _check_complete(path, c3d)
    given = body_mass
    body_mass = body_mass or _c3d_body_mass(c3d, path)
    if not body_mass:
        raise DataError(f"{path}: body mass is not in the file: give --mass (kg)")
    # event times count from the start of the recording, samples from the first stored frame
    start = c3d["header"]["points"]["first_frame"] / float(c3d["header"]["points"]["frame_rate"])
    events = [(t - start, side, kind) for t, side, kind in _c3d_events(c3d, path)]
    said = []
    if not speed:
        measured = _c3d_marker_speed(c3d, events)
        if measured is None:
            raise DataError(
                f"{path}: walking speed is not in the file and no pelvis markers over whole "
                "strides give it: give --speed (m/s)"
            )
        speed, speed_note = measured
        said.append(speed_note)
    rate = float(c3d["header"]["analogs"]["frame_rate"])
    force_unit = plates[0].get("unit_force", "N")
    position_unit = plates[0].get("unit_position", "mm")
    scale = {"N": 1.0, "kN": 1000.0}.get(force_unit, 1.0)
    position_scale = {"mm": 1e-3, "m": 1.0}.get(position_unit, 1e-3)
    forces = [np.asarray(p["force"], dtype=float) * scale for p in plates]
    cops = [np.asarray(p["center_of_pressure"], dtype=float) * position_scale for p in plates]
    said.insert(0, f"units: force {force_unit}, position {position_unit}")
    if not given:
        said.append(f"body mass {body_mass:g} kg from the file (--mass overrides)")
    leg, leg_note = _c3d_leg_length(c3d)
    if leg_note:
        said.append(leg_note)
    data = _oriented(path, rate, forces, cops, events, body_mass, speed, forward, "; ".join(said))
    return dataclasses.replace(data, leg_length=leg)


def _oriented(path, rate, forces, cops, events, body_mass, speed, forward, units) -> GaitData:
    """The ensemble of per-plate (3, n) lab-frame forces (N) and COPs (m, or None) in the
    frame the data show (or ``forward`` says)."""
    try:
        frame = detect_frame(forces, forward)
    except FrameError as error:
        raise DataError(f"{path}: {error}") from None
    trial = _Trial(
        rate,
        [frame.forward.of(f) for f in forces],
        [frame.up.of(f) for f in forces],
        [None if c is None else frame.forward.of(c) for c in cops],
        events,
        (frame.describe(), units),
    )
    return ensemble(trial, body_mass, speed, str(path))


#: OpenSim ground-reaction columns: <prefix>ground_force_v[xyz] and _p[xyz] per plate.
MOT_FORCE = re.compile(r"^(?P<plate>.*?)ground_force_v(?P<axis>[xyz])$")


def load_mot(
    path, body_mass: float | None = None, speed: float | None = None, forward: str | None = None
) -> GaitData:
    """An OpenSim ground-reaction file (.mot / .sto, as OpenSim's tools read and write it: a
    header ending in ``endheader``, then ``time`` and per plate ``<prefix>ground_force_vx/vy/vz``
    in N and ``..._px/py/pz`` in m; y is up by OpenSim's convention, and both axes are checked
    against the forces).  Needs ``body_mass`` and ``speed``."""
    path = regular_file(Path(path))
    if not body_mass or not speed:
        raise DataError(f"{path}: an OpenSim file needs --mass (kg) and --speed (m/s)")
    text = _read_text(path)
    lines = text.splitlines()
    try:
        end = next(i for i, line in enumerate(lines) if line.strip().lower() == "endheader")
    except StopIteration:
        raise DataError(f"{path}: not an OpenSim .mot/.sto file (no 'endheader' line)") from None
    if end + 1 >= len(lines):
        raise DataError(f"{path}: no column names after 'endheader'")
    names = lines[end + 1].split()
    plates: dict[str, dict[str, int]] = {}
    for index, name in enumerate(names):
        match = MOT_FORCE.match(name)
        if match:
            plates.setdefault(match["plate"], {})[match["axis"]] = index
    plates = {k: v for k, v in plates.items() if set(v) == set("xyz")}
    if "time" not in names or not plates:
        raise DataError(
            f"{path}: need a 'time' column and ground_force_vx/vy/vz columns of at least one "
            f"plate (columns: {', '.join(names[:8])} ...)"
        )
    try:
        table = np.loadtxt(io.StringIO("\n".join(lines[end + 2 :])), ndmin=2)
    except ValueError as error:
        raise DataError(f"{path}: a data row is not numeric or is short ({error})") from None
    if table.shape[0] < 10 or table.shape[1] != len(names):
        raise DataError(
            f"{path}: need at least 10 rows of {len(names)} numbers, got {table.shape[0]} "
            f"rows of {table.shape[1]}"
        )
    if not np.all(np.isfinite(table)):
        raise DataError(f"{path}: a value is not a finite number")
    rate, rate_notes = sample_rate(path, table[:, names.index("time")], "time")
    _check_mot_header(path, lines[:end], table.shape, table[:, names.index("time")])
    forces, cops = [], []
    for prefix, columns in plates.items():
        forces.append(np.array([table[:, columns[a]] for a in "xyz"]))
        position = [f"{prefix}ground_force_p{a}" for a in "xyz"]
        cops.append(
            np.array([table[:, names.index(n)] for n in position])
            if all(n in names for n in position)
            else None
        )
    units = "; ".join(("units: N, m", *rate_notes))
    return _oriented(path, rate, forces, cops, [], body_mass, speed, forward, units)


def _check_mot_header(path: Path, header: list[str], shape: tuple[int, int], t) -> None:
    """The header's nRows / nColumns and time range (SIMM's ``range t0 t1``), where it states
    them, against the table read: a file cut short or with rows lost would otherwise be read
    at a wrong length or rate."""
    for line in header:
        name, _, value = line.partition("=")
        name = name.strip()
        ranged = re.match(r"^range[=\s]+(\S+)\s+(\S+)\s*$", line.strip(), re.IGNORECASE)
        if ranged:
            try:
                declared = (float(ranged[1]), float(ranged[2]))
            except ValueError:
                raise DataError(
                    f"{path}: header line {line.strip()!r} is not 'range t0 t1'"
                ) from None
            step = (t[-1] - t[0]) / max(len(t) - 1, 1)
            if max(abs(declared[0] - t[0]), abs(declared[1] - t[-1])) > step:
                raise DataError(
                    f"{path}: the header's time range {declared[0]:g}-{declared[1]:g} s is not "
                    f"the table's {t[0]:g}-{t[-1]:g} s (cut short?)"
                )
            continue
        if name.lower() not in ("nrows", "ncolumns"):
            continue
        try:
            declared = int(value)
        except ValueError:
            raise DataError(f"{path}: header line {line.strip()!r} is not 'key=integer'") from None
        rows = name.lower() == "nrows"
        read = shape[0] if rows else shape[1]
        if declared != read:
            raise DataError(
                f"{path}: the header declares {name}={declared} but the table has {read} "
                f"{'rows' if rows else 'columns'} (cut short?)"
            )


#: A time column whose samples stray from even spacing by more than this share of a step is
#: refused (a gap, a repeated block); below it the time was rounded when written.
TIME_JITTER_SHARE = 0.5
#: Steps between rows differing by more than this share of the mean step: a rounded column.
ROUNDED_SHARE = 1e-3


def sample_rate(path, t: np.ndarray, column: str) -> tuple[float, tuple[str, ...]]:
    """The sampling rate (Hz) of a time column from its whole span, (n - 1) / (t_last -
    t_first), and a note when the times were rounded (the steps between rows then differ,
    and one step's reciprocal misreads the rate: 588.2 Hz for a 600 Hz file at 3 decimals)."""
    if np.any(np.diff(t) <= 0):
        raise DataError(f"{path}: the time column {column} must increase from row to row")
    step = (t[-1] - t[0]) / (len(t) - 1)
    stray = float(np.max(np.abs(t - (t[0] + step * np.arange(len(t))))))
    if stray > TIME_JITTER_SHARE * step:
        raise DataError(
            f"{path}: the time column {column} is not evenly sampled (a row lies "
            f"{stray / step:.2g} steps off even spacing: rows missing or repeated?)"
        )
    rate = 1.0 / step
    steps = np.diff(t)
    if np.ptp(steps) > ROUNDED_SHARE * step:
        return rate, (
            f"time column rounded (steps {steps.min():.6g}-{steps.max():.6g} s): rate "
            f"{rate:.6g} Hz from the whole time span",
        )
    return rate, ()


def _check_complete(path: Path, c3d) -> None:
    """A C3D cut short still parses (ezc3d then shortens its own idea of the last frame), so
    compare the frames the raw file header declares with the frames actually read."""
    with open(path, "rb") as handle:
        header = handle.read(512)
        handle.seek(max(header[0] - 1, 0) * 512)
        parameters = handle.read(4)
    order = ">" if len(parameters) == 4 and parameters[3] == 86 else "<"  # 86: MIPS, big-endian
    first, last = struct.unpack(order + "HH", header[6:10])
    if last == 0xFFFF:  # more frames than 16 bits hold: the header cannot tell
        return
    declared = last - first + 1
    points = np.asarray(c3d["data"]["points"])
    analogs = np.asarray(c3d["data"]["analogs"])
    rates = c3d["header"]["analogs"]["frame_rate"], c3d["header"]["points"]["frame_rate"]
    per_frame = max(round(rates[0] / rates[1]), 1)  # analog samples per frame (not "size")
    read = points.shape[-1] if points.size else analogs.shape[-1] // per_frame
    if read < declared:
        raise DataError(
            f"{path}: the file is incomplete: its header declares {declared} frames "
            f"but only {read} are stored (cut short?)"
        )


#: Marker sets whose mean position is the pelvis (or sacrum), for the walking speed.
PELVIS_MARKERS = (
    ("L_IAS", "R_IAS", "L_IPS", "R_IPS"),
    ("LASI", "RASI", "LPSI", "RPSI"),
    ("SACR",),
    ("SACRUM",),
)
#: A pelvis slower than this (m/s) over a stride is on a treadmill: no walking speed from it.
MIN_MARKER_SPEED = 0.2


def _c3d_marker_speed(c3d, events) -> tuple[float, str] | None:
    """The walking speed (m/s) from the pelvis markers over each whole stride (one foot's
    strike to its next: the pelvis's sway and bob return, so the displacement is the
    progression), averaged over the strides, with a note giving its SD; None without pelvis
    markers, whole strides, or with a pelvis that does not travel (a treadmill)."""
    labels = list(c3d["parameters"].get("POINT", {}).get("LABELS", {}).get("value", []))
    names = next((set_ for set_ in PELVIS_MARKERS if all(n in labels for n in set_)), None)
    if names is None:
        return None
    points = np.asarray(c3d["data"]["points"], dtype=float)
    unit = c3d["parameters"]["POINT"].get("UNITS", {}).get("value", ["mm"])
    scale = 1e-3 if (unit[0] if len(unit) else "mm").strip() == "mm" else 1.0
    pelvis = scale * points[:3, [labels.index(n) for n in names], :].mean(axis=1)
    rate = float(c3d["header"]["points"]["frame_rate"])
    speeds = []
    for side in {s for _, s, _ in events}:
        strikes = sorted(t for t, s, kind in events if s == side and kind == "strike")
        for t0, t1 in zip(strikes, strikes[1:]):
            a, b = round(t0 * rate), round(t1 * rate)
            if not (0 <= a < b < pelvis.shape[1]):
                continue
            shift = pelvis[:, b] - pelvis[:, a]
            if np.all(np.isfinite(shift)):
                speeds.append(float(np.linalg.norm(shift)) / ((b - a) / rate))
    if not speeds or min(speeds) < MIN_MARKER_SPEED:
        return None
    speed = float(np.mean(speeds))
    spread = f"SD {np.std(speeds, ddof=1):.3f} m/s" if len(speeds) > 1 else "SD not measurable"
    return speed, (
        f"walking speed {speed:.3f} m/s from the pelvis markers ({', '.join(names)}) over "
        f"{len(speeds)} strides, {spread} (--speed overrides; --speed-sd adds its SD)"
    )


def _subject_values(c3d) -> dict:
    """A SUBJECT group's LABELS -> VALUES and UNITS (Schreiber & Moissenet's layout: weight
    in kg, R_legLength and L_legLength in m), as parameters {label: {"value": ..., "unit":
    ...}} (unit "" where the group has no UNITS)."""
    group = c3d["parameters"].get("SUBJECT", {})
    if "LABELS" not in group or "VALUES" not in group:
        return {}
    labels = list(group["LABELS"]["value"])
    values = np.ravel(group["VALUES"]["value"])
    units = list(group.get("UNITS", {}).get("value", [])) + [""] * len(labels)
    return {label: {"value": [v], "unit": unit} for label, v, unit in zip(labels, values, units)}


#: Plausible leg lengths (m, hip to floor); a stated one outside is not taken as the model's H.
LEG_LENGTH_RANGE = (0.2, 1.5)
#: Length units a C3D parameter may state, in m.
LENGTH_UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}


def _c3d_leg_length(c3d) -> tuple[float, str]:
    """The mean of the left and right leg lengths (m) a C3D states, and the note saying which
    parameters gave it: PROCESSING's LLegLength / RLegLength (Vicon Plug-in Gait, mm) or
    SUBJECT's L_legLength / R_legLength (in the group's UNITS, m when it has none), rounded to
    the mm (so that ``--height`` as the note shows it is the same H); NaN and "" without both,
    in another unit, or with one outside LEG_LENGTH_RANGE."""
    for group, params, keys in (
        ("PROCESSING", c3d["parameters"].get("PROCESSING", {}), ("LLegLength", "RLegLength")),
        ("SUBJECT", _subject_values(c3d), ("L_legLength", "R_legLength")),
    ):
        try:
            stated = [float(np.ravel(params[k]["value"])[0]) for k in keys]
        except (KeyError, IndexError, TypeError, ValueError):
            continue
        unit = params[keys[0]].get("unit") or ("mm" if group == "PROCESSING" else "m")
        if unit not in LENGTH_UNITS:
            continue
        legs = [v * LENGTH_UNITS[unit] for v in stated]
        if all(LEG_LENGTH_RANGE[0] < leg < LEG_LENGTH_RANGE[1] for leg in legs):
            leg = round(float(np.mean(legs)), 3)
            shown = " and ".join(f"{k} {v:.4g} {unit}" for k, v in zip(keys, stated))
            return leg, (
                f"leg length {leg:.3f} m, the mean of {group}:{shown} to the mm: the model's H "
                "(--height overrides)"
            )
    return math.nan, ""


def _c3d_body_mass(c3d, path) -> float | None:
    """The body mass (kg) a C3D's PROCESSING, SUBJECTS or SUBJECT group states, None when it
    states none; a value that is not a positive number is refused naming the parameter."""
    for group in ("PROCESSING", "SUBJECTS", "SUBJECT"):
        params = c3d["parameters"].get(group, {}) if group != "SUBJECT" else _subject_values(c3d)
        for key in ("Bodymass", "BODYMASS", "MASS", "weight", "mass"):
            if key in params:
                value = np.ravel(params[key]["value"])
                try:
                    mass = float(value[0])
                except (IndexError, TypeError, ValueError):
                    raise DataError(
                        f"{path}: parameter {group}:{key} = {list(value)[:3]} is not a body "
                        "mass in kg: give --mass"
                    ) from None
                if not (math.isfinite(mass) and mass > 0):
                    raise DataError(
                        f"{path}: parameter {group}:{key} = {mass:g} is not a body mass in kg: "
                        "give --mass"
                    )
                return mass
    return None


def _c3d_events(c3d, path="") -> list[tuple[float, str, str]]:
    """(time s, side, "strike" | "off") of a C3D's EVENT group; a group whose LABELS, CONTEXTS
    and TIMES (2 rows: minutes, seconds) do not fit together is refused naming them."""
    events = c3d["parameters"].get("EVENT", {})
    if "LABELS" not in events:
        return []
    try:
        times = np.asarray(events["TIMES"]["value"], dtype=float)
        labels = list(events["LABELS"]["value"])
        contexts = list(events["CONTEXTS"]["value"])
    except (KeyError, TypeError, ValueError):
        raise DataError(
            f"{path}: parameters EVENT:TIMES / LABELS / CONTEXTS are missing or not numbers "
            "and names"
        ) from None
    if times.ndim != 2 or times.shape[0] != 2 or not times.shape[1] >= len(labels):
        raise DataError(
            f"{path}: parameter EVENT:TIMES has shape {times.shape}, not 2 rows (minutes, "
            f"seconds) of one column per each of the {len(labels)} EVENT:LABELS"
        )
    out = []
    for minutes, t, label, side in zip(times[0], times[1], labels, contexts):
        kind = "strike" if "strike" in label.lower() else "off" if "off" in label.lower() else None
        if kind:
            out.append((float(60.0 * minutes + t), side.strip().lower(), kind))
    return out


def load_force_table(
    path,
    body_mass: float | None,
    speed: float | None,
    *,
    time="TimeStamp",
    forward="FP2.ForX",
    vertical="FP2.ForY",
    moment="FP2.MomZ",
) -> GaitData:
    """A table of one plate with one foot at a time (e.g. GaitAnalysisToolKit's rawdata.txt):
    header row of names (a leading '%' is ignored), forces in N; COP = moment / vertical.
    Needs ``body_mass`` and ``speed`` (checked once the columns are found)."""
    path = regular_file(Path(path))
    try:
        with open(path, encoding="utf-8", errors="strict") as handle:
            skip, header = 0, ""
            for header in handle:
                skip += 1
                if header.strip():
                    break
    except (OSError, UnicodeDecodeError) as error:
        raise DataError(f"{path}: cannot read ({error})") from None
    names = header.lstrip("%#").replace(",", " ").split()
    missing = [c for c in (time, forward, vertical) if c not in names]
    if missing:
        raise DataError(
            f"{path}: no column {', '.join(missing)} (columns: {', '.join(names[:8])} ...)"
        )
    if not body_mass or not speed:
        raise DataError(f"{path}: a force table needs --mass (kg) and --speed (m/s)")
    wanted = [name for name in (time, forward, vertical, moment) if name in names]
    try:  # only the columns used: memory about that of the numbers, not of the text
        columns = np.loadtxt(
            path,
            skiprows=skip,
            usecols=[names.index(n) for n in wanted],
            delimiter="," if "," in header else None,
            ndmin=2,
        )
    except ValueError as error:
        raise DataError(f"{path}: a data row is not numeric or is short ({error})") from None
    data = dict(zip(wanted, columns.T))
    if len(data[time]) < 10:
        raise DataError(f"{path}: need at least 10 data rows")
    if not all(np.all(np.isfinite(data[c])) for c in (time, forward, vertical)):
        raise DataError(
            f"{path}: a value in {time}, {forward} or {vertical} is not a finite number"
        )
    rate, rate_notes = sample_rate(path, data[time], time)
    fy = data[vertical]
    cop = None
    if moment in data:
        with np.errstate(divide="ignore", invalid="ignore"):
            cop = np.where(np.abs(fy) > 1.0, data[moment] / fy, 0.0)
    trial = _Trial(rate, [data[forward]], [fy], [cop], [], rate_notes)
    return ensemble(trial, body_mass, speed, str(path))


def load(
    path, body_mass: float | None = None, speed: float | None = None, forward: str | None = None
) -> GaitData:
    """Pick the loader from the file: C3D and OpenSim .mot/.sto by extension, averaged CSV by its
    first line, else a force table (which needs ``body_mass`` and ``speed``).  ``forward``
    (``+x``, ``-y``, ...) overrides the walking direction a C3D or OpenSim file shows."""
    path = regular_file(Path(path))
    suffix = path.suffix.lower()
    if forward is not None and suffix not in (".c3d", ".mot", ".sto"):
        raise DataError(f"{path}: --forward applies to C3D and OpenSim files only")
    if suffix in (".c3d", ".mot", ".sto"):
        loader = load_c3d if suffix == ".c3d" else load_mot
        data = loader(path, body_mass, speed, forward)
        _check_fx_sign(path, data.percent, data.fx_mean)
        return data
    head = _read_text(path).split("\n", 1)[0].strip()
    if head == CSV_MAGIC:
        data = load_averaged_csv(path)
        if speed and not math.isclose(speed, data.speed, rel_tol=1e-9):
            raise DataError(
                f"{path}: the file gives speed {data.speed:g} m/s; --speed {speed:g} "
                "conflicts with it (leave --speed out for averaged curves)"
            )
        if body_mass:
            data.body_mass = body_mass
        return data
    data = load_force_table(path, body_mass, speed)
    _check_fx_sign(path, data.percent, data.fx_mean)
    return data
