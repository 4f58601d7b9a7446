"""A traveller's preferences: a factor alpha per mode, banned modes, and T_max."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from ._files import read_yaml
from .errors import ProfileError
from .modes import Mode

#: The seed paper's factor for a mode that is "not preferred".
NOT_PREFERRED = 1e5


MAX_TRANSITIONS = 20  #: ten rentals in one journey; the MILP grows with each layer


@dataclass(frozen=True)
class Preferences:
    """Preferences of one traveller.

    Attributes
    ----------
    alpha : factor per mode on that mode's leg times (1 = neutral); modes not named get 1.
    banned : modes the traveller will not use (walking cannot be banned).
    max_transitions : T_max, the most mode changes (walk -> e-bike -> walk is 2).
    """

    alpha: Mapping[Mode, float] = field(default_factory=dict)
    banned: frozenset[Mode] = frozenset()
    max_transitions: int = 4

    def __post_init__(self):
        for mode, value in self.alpha.items():
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ProfileError("alpha must be a finite number > 0", field=f"alpha.{mode}",
                                   value=value)
        if Mode.WALK in self.banned:
            raise ProfileError("walking cannot be banned: every journey starts and ends on foot",
                               field="ban", value="walk")
        if not isinstance(self.max_transitions, int) or not 0 <= self.max_transitions <= \
                MAX_TRANSITIONS:
            raise ProfileError(f"max_transitions must be a whole number in [0, "
                               f"{MAX_TRANSITIONS}]", field="max_transitions",
                               value=self.max_transitions)

    def factor(self, mode: Mode) -> float:
        return float(self.alpha.get(mode, 1.0))

    def allows(self, mode: Mode) -> bool:
        return mode not in self.banned

    @classmethod
    def build(cls, *, alpha: Mapping[str, float] | None = None, ban: Iterable[str] = (),
              max_transitions: int = 4, file=None) -> Preferences:
        """Preferences from names, as given on the command line or in a profile."""
        try:
            parse = lambda x, f: Mode.parse(x, file=file, field=f, error=ProfileError)  # noqa: E731
            parsed = {parse(k, "alpha"): v for k, v in (alpha or {}).items()}
            banned = frozenset(parse(b, "ban") for b in ban)
            return cls(parsed, banned, max_transitions)
        except ProfileError as exc:
            raise ProfileError(str(exc).split(" (")[0], file=file, field=exc.field,
                               value=exc.value) from None


_PROFILE_KEYS = {"alpha", "ban", "max_transitions"}


def profile_from_mapping(doc, *, file=None, where: str = "") -> Preferences:
    """Preferences from a mapping ``{alpha: {mode: x}, ban: [mode], max_transitions: n}``."""
    prefix = f"{where}." if where else ""
    if not isinstance(doc, Mapping):
        raise ProfileError("a profile is a mapping", file=file, field=where or "(top level)",
                           value=doc)
    unknown = set(doc) - _PROFILE_KEYS
    if unknown:
        key = sorted(unknown)[0]
        raise ProfileError(f"unknown key; expected some of {sorted(_PROFILE_KEYS)}", file=file,
                           field=prefix + key, value=key)
    alpha = doc.get("alpha") or {}
    if not isinstance(alpha, Mapping):
        raise ProfileError("alpha must map mode -> factor", file=file, field=prefix + "alpha",
                           value=alpha)
    for k, v in alpha.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or v <= 0:
            raise ProfileError("alpha must be a finite number > 0", file=file,
                               field=f"{prefix}alpha.{k}", value=v)
    ban = doc.get("ban") or []
    if isinstance(ban, str):
        ban = [ban]
    if not isinstance(ban, list):
        raise ProfileError("ban must be a list of modes", file=file, field=prefix + "ban",
                           value=ban)
    tmax = doc.get("max_transitions", 4)
    if isinstance(tmax, bool) or not isinstance(tmax, int) or not 0 <= tmax <= MAX_TRANSITIONS:
        raise ProfileError(f"max_transitions must be a whole number in [0, {MAX_TRANSITIONS}]",
                           file=file, field=prefix + "max_transitions", value=tmax)
    return Preferences.build(alpha=alpha, ban=ban, max_transitions=tmax, file=file)


def load_profile(path: str | Path) -> Preferences:
    """Read a profile YAML file (keys ``alpha``, ``ban``, ``max_transitions``)."""
    path = Path(path)
    return profile_from_mapping(read_yaml(path, ProfileError, "profile"), file=path)
