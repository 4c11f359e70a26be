"""Table options of the oleo-gear commands: a metering pin or a tyre curve from a CSV file."""

from __future__ import annotations

from ..errors import InputError

#: option -> (columns of the file for messages, their dimensions (a header unit converts), x field, y field,
#: further overrides)
TABLE_FILES = {
    "pin": (("stroke m", "pin area m^2"), ("length", "area"), "pin_s", "pin_a", {}),
    "tyre_curve": (("deflection m", "static load N"), ("length", "force"), "tyre_d", "tyre_f", {"tyre_table": 1.0}),
}


def add_table_options(parser) -> None:
    """Add ``--pin FILE.csv`` and ``--tyre-curve FILE.csv``.

    Parameters
    ----------
    parser : argparse.ArgumentParser
    """
    parser.add_argument("--pin", metavar="FILE.csv",
                        help="metering pin: CSV of knots 'stroke [m], pin area [m^2]' (any number >= 2; the net orifice "
                             "area is Ao minus the pin area, held beyond the last knot; a header's units, e.g. "
                             "'stroke [mm]', are converted)")
    parser.add_argument("--tyre-curve", metavar="FILE.csv",
                        help="tyre static load-deflection curve: CSV of knots 'deflection [m], load [N]' from (0, 0), "
                             "continued along its last segment, load strictly increasing (sets tyre_table=1; a header's "
                             "units, e.g. 'load [kN]', are converted)")


def table_overrides(args, overrides: dict) -> dict:
    """``overrides`` plus the table columns read from ``--pin`` / ``--tyre-curve``.

    Parameters
    ----------
    args : argparse.Namespace
    overrides : dict
        The ``--set`` overrides.

    Returns
    -------
    dict

    Raises
    ------
    InputError
        A malformed file, or a ``--set`` of a parameter the file sets.
    """
    from ..core.tables import read_table_csv

    out = dict(overrides)
    for option, (columns, dims, xname, yname, extra) in TABLE_FILES.items():
        path = getattr(args, option, None)
        if path is None:
            continue
        clash = sorted(set(extra) & set(overrides))
        if clash:
            raise InputError(f"--{option.replace('_', '-')} sets {', '.join(clash)}; do not --set it too")
        x, y = read_table_csv(path, columns, dims)
        out.update({xname: tuple(x.tolist()), yname: tuple(y.tolist()), **extra})
    return out
