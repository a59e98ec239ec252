"""The command line's argument types, parsing helpers and help format, shared by every command."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from .._errors import HarvestBenchError
from .._limits import MAX_SEED, MAX_TIME_LIMIT_S


def parse_options(pairs: list[str]) -> dict:
    import yaml

    from .._fields import parse_value

    options = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key.strip() or len(pair) > 1000:
            raise HarvestBenchError(f"--option expects KEY=VALUE (at most 1000 characters), got {pair[:80]!r}")
        try:
            options[key.strip()] = parse_value(value)  # numbers, true/false, lists as YAML writes them
        except yaml.YAMLError:
            options[key.strip()] = value  # a text; the planner's options say whether it fits
    return options


def names(items: list[str] | None, flag: str) -> list[str]:
    """The comma-separated names of a repeatable flag; a flag given with no name in it is an error."""
    if not items:
        return []
    names = [n.strip() for item in items for n in item.split(",") if n.strip()]
    if not names:
        raise HarvestBenchError(f"{flag}: expected one or more names separated by commas, got {','.join(items)!r}")
    return names


def progress_printer(what: str):
    """progress(done, total): one line on stderr, rewritten in place on a terminal, every tenth elsewhere."""
    def progress(done: int, total: int) -> None:
        if sys.stderr.isatty():
            print(f"\r\033[K  {done}/{total} {what}", end="\n" if done == total else "", file=sys.stderr, flush=True)
        elif done == total or done % max(1, total // 10) == 0:
            print(f"  {done}/{total} {what}", file=sys.stderr, flush=True)
    return progress


def speed_list(text: str) -> list[float]:
    """'0.5,1,2' as a list of positive speed factors."""
    try:
        speeds = [float(t) for t in text.split(",") if t.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected factors like 0.5,1,2, got {text!r}") from None
    if not speeds or not all(0.05 <= k <= 20 for k in speeds):
        raise argparse.ArgumentTypeError(f"expected factors in [0.05, 20] like 0.5,1,2, got {text!r}")
    return speeds


def length_list(high: float):
    """An argparse type: '0,0.005,0.01' as a list of lengths in [0, high] metres, each once."""
    def parse(text: str) -> list[float]:
        try:
            values = [float(t) for t in text.split(",") if t.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected lengths in metres like 0,0.005,0.01, got {text!r}"[:160]) from None
        if not values or not all(0.0 <= v <= high for v in values):
            raise argparse.ArgumentTypeError(f"expected lengths in [0, {high:g}] m like 0,0.005,0.01, got {text!r}"[:160])
        if len(set(values)) != len(values):
            raise argparse.ArgumentTypeError(f"a value is listed twice in {text!r}"[:160])
        return values
    return parse


def seed_list(text: str) -> list[int]:
    """'0-9' or '0,3,5' (or both, '0-4,7') as a list of seeds."""
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        low, _, high = part.partition("-")
        try:
            first, last = int(low), int(high) if high else int(low)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected seeds like 0-9 or 0,3,5, got {text!r}") from None
        if first < 0 or last < first or last > MAX_SEED or last - first > 1000:
            raise argparse.ArgumentTypeError(f"expected seeds like 0-9 or 0,3,5, got {text!r}")
        seeds.extend(range(first, last + 1))
    seen: set[int] = set()
    for seed in seeds:
        if seed in seen:
            raise argparse.ArgumentTypeError(f"seed {seed} is listed twice in {text!r} (its row would run and count "
                                             "twice)")
        seen.add(seed)
    return seeds


def number(kind: type, low: float | None = None, high: float | None = None, low_open: bool = False,
            what: str = "number"):
    """An argparse type: a finite `kind` (int or float) in its range; else an error that says what it expects."""
    def parse(text: str):
        try:
            value = kind(text)
        except (TypeError, ValueError):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if kind is float and not np.isfinite(value):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        if low is not None and (value <= low if low_open else value < low):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        if high is not None and value > high:
            raise argparse.ArgumentTypeError(f"expected {what} of at most {high:g}, got {text!r}")
        return value
    return parse


SECONDS = number(float, 0.0, MAX_TIME_LIMIT_S, low_open=True, what="a positive number of seconds")


SECONDS_OR_ZERO = number(float, 0.0, MAX_TIME_LIMIT_S, what="a number of seconds of at least 0")


SEED = number(int, 0, MAX_SEED, what="an integer seed of at least 0")


COUNT = number(int, 1, 1_000_000, what="a positive integer")


def port(text: str) -> int:
    """An argparse type: a TCP port a user may open (1024-65535)."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if not 1024 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"expected a port number from 1024 to 65535, got {text!r}")
    return value


class HelpFormatter(argparse.HelpFormatter):
    """Help that shows every option's default (unless its text already says it)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        unset = action.default is None or action.default is False or action.default == [] \
            or action.default is argparse.SUPPRESS
        if "default" not in text and not unset and action.option_strings:
            text += " (default: %(default)s)"
        return text


#: where commands write when not told otherwise (ignored by git: never over the repository's files)
OUTPUT_DIR = Path("reports") / "runs"


def viewer_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--port", type=port, default=8080, help="viewer port (the next free one if it is taken)")
    p.add_argument("--host", default="127.0.0.1", help="viewer address (0.0.0.0: reachable from other machines)")


def plural(count: int, noun: str) -> str:
    """'1 trial', '48 trials'."""
    return f"{count:,} {noun}{'' if count == 1 else 's'}"


def command_age_s() -> float:
    """Seconds since harvestbench was imported: the command's start-up (its imports) included, Python's
    own start (tens of milliseconds) not. (Linux's process start time would be when the process was
    forked, which for the last command of `bash -c 'a && b'` or a subshell is when the line began.)"""
    import harvestbench

    return time.monotonic() - harvestbench._IMPORTED_AT
