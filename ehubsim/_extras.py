"""The optional parts of the install and what each command needs of them.

    pip install ehubsim                 # routing, the closed loop, placement, GBFS
    pip install 'ehubsim[studies]'      # + studies on Dask (results as parquet)
    pip install 'ehubsim[plots]'        # + run and study reports (matplotlib)
    pip install 'ehubsim[cbc]'          # + COIN-OR CBC, the MILP's second solver
    pip install 'ehubsim[all]'          # all of them
"""

from __future__ import annotations

import importlib.util

from .errors import EhubsimError

#: extra -> the modules it installs
EXTRAS = {"studies": ("dask", "distributed", "pandas", "pyarrow"), "plots": ("matplotlib",),
          "cbc": ("cbcbox",)}


class MissingExtra(EhubsimError, ImportError):
    """A command needs an optional part of the install that is not there."""


def missing(extra: str) -> list[str]:
    """The modules of ``extra`` that cannot be imported."""
    return [m for m in EXTRAS[extra] if importlib.util.find_spec(m) is None]


def advice(extra: str, what: str) -> str:
    """What to say when ``what`` needs ``extra`` and it is missing."""
    return (f"{what} needs the {extra!r} extra ({', '.join(missing(extra))} not installed): "
            f"pip install 'ehubsim[{extra}]'")


def need(extra: str, what: str) -> None:
    """Raise :class:`MissingExtra` naming ``extra`` and how to install it unless its modules
    are importable; ``what`` is the command or feature that needs it."""
    if missing(extra):
        raise MissingExtra(advice(extra, what))
