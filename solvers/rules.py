"""Validation rules that live beside the inputs they check.

An input dataclass declares each field with ``param(default, rule, scale=...)``: the rule (a number
with its unit and bounds, a choice, a flag, a list) checks the value as a config gives it, and
``scale`` converts that value to SI (``RPM`` for a speed given in rpm, ``DEG`` for an angle in
degrees). ``from_mapping(cls, mapping, prefix)`` builds the input from a config section and names the
key (``prefix`` + field), the value and the rule on the first broken rule; constructing an input
directly checks the same rules on its SI values (``check``). Relations between the fields of one input
(``friction_dynamic <= friction_static``) are the input's ``relations()``; relations between inputs
belong to whoever combines them (``pipeline.schema``)."""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import MISSING, dataclass
from typing import Any

RPM = 2.0 * math.pi / 60.0  #: rad/s per rpm
DEG = math.pi / 180.0  #: rad per degree


class InputError(ValueError):
    """A value that breaks a rule; the message names the key, the value and the rule. ``keys`` are the
    field names it mentions, so that ``under(prefix)`` can name them as config keys."""

    def __init__(self, message: str, keys: Iterable[str] = ()):
        super().__init__(message)
        self.keys = tuple(keys)

    def under(self, prefix: str) -> InputError:
        """The same error with every mentioned key written ``prefix + key`` (e.g. ``rub.`` + ``mu``)."""
        if not prefix:
            return self
        text = str(self)
        for key in sorted(set(self.keys), key=len, reverse=True):
            text = re.sub(rf"(?<![\w.]){re.escape(key)}(?![\w])", prefix + key, text)
        return InputError(text, tuple(prefix + k for k in self.keys))


@dataclass(frozen=True)
class Number:
    """A finite real number [unit] with optional bounds; ``integer`` asks for a whole number."""

    unit: str
    gt: float | None = None
    ge: float | None = None
    le: float | None = None
    lt: float | None = None
    integer: bool = False

    def check(self, key: str, value: Any) -> None:
        kind = "an integer" if self.integer else "a number"
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(f"{key} = {value!r}: must be {kind} [{self.unit}]", [key])
        if not math.isfinite(value):
            raise InputError(f"{key} = {value!r}: must be finite [{self.unit}]", [key])
        if self.integer and not float(value).is_integer():
            raise InputError(f"{key} = {value!r}: must be an integer [{self.unit}]", [key])
        for bound, holds, text in ((self.gt, float.__gt__, ">"), (self.ge, float.__ge__, ">="),
                                   (self.lt, float.__lt__, "<"), (self.le, float.__le__, "<=")):
            if bound is not None and not holds(float(value), float(bound)):
                raise InputError(f"{key} = {value!r}: must be {text} {bound:g} [{self.unit}]", [key])

    def describe(self) -> str:
        bounds = [f"{op} {b:g}" for b, op in ((self.gt, ">"), (self.ge, ">="), (self.lt, "<"), (self.le, "<="))
                  if b is not None]
        return f"[{self.unit}]" + (f" {', '.join(bounds)}" if bounds else "") + (", integer" if self.integer else "")


@dataclass(frozen=True)
class Choice:
    """One of ``options``."""

    options: tuple[str, ...]

    def check(self, key: str, value: Any) -> None:
        if value not in self.options:
            raise InputError(f"{key} = {value!r}: unknown option; allowed: {', '.join(self.options)}", [key])

    def describe(self) -> str:
        return "one of " + " | ".join(self.options)


@dataclass(frozen=True)
class Flag:
    """true or false."""

    def check(self, key: str, value: Any) -> None:
        if not isinstance(value, bool):
            raise InputError(f"{key} = {value!r}: must be true or false", [key])

    def describe(self) -> str:
        return "true | false"


@dataclass(frozen=True)
class Text:
    """Any string (a label)."""

    def check(self, key: str, value: Any) -> None:
        if not isinstance(value, str):
            raise InputError(f"{key} = {value!r}: must be a text", [key])

    def describe(self) -> str:
        return "text"


@dataclass(frozen=True)
class Maybe:
    """None (null in YAML) or a value that ``rule`` accepts."""

    rule: Number | Choice | Flag | Text

    def check(self, key: str, value: Any) -> None:
        if value is not None:
            self.rule.check(key, value)

    def describe(self) -> str:
        return f"null or {self.rule.describe()}"


@dataclass(frozen=True)
class Either:
    """A value that one of ``rules`` accepts (e.g. 'auto' or a number)."""

    rules: tuple

    def check(self, key: str, value: Any) -> None:
        for rule in self.rules:
            try:
                rule.check(key, value)
                return
            except InputError:
                pass
        raise InputError(f"{key} = {value!r}: must be {self.describe()}", [key])

    def describe(self) -> str:
        return " or ".join(("a number " if isinstance(r, Number) else "") + r.describe().removeprefix("one of ")
                           for r in self.rules)


@dataclass(frozen=True)
class ListOf:
    """A list of at least ``min_len`` items, each checked by ``item``."""

    item: Number | Choice | Text
    min_len: int = 1

    def check(self, key: str, value: Any) -> None:
        if not isinstance(value, (list, tuple)) or len(value) < self.min_len:
            raise InputError(f"{key} = {value!r}: must be a list of at least {self.min_len} items", [key])
        for i, v in enumerate(value):
            self.item.check(f"{key}[{i}]", v)

    def describe(self) -> str:
        return f"list of {self.item.describe()}"


Rule = Number | Choice | Flag | Text | ListOf | Maybe | Either


def param(default: Any = MISSING, rule: Rule | None = None, *, scale: float = 1.0, config: bool = True) -> Any:
    """A dataclass field with its rule; ``scale`` [SI unit per config unit] converts the config value
    to the stored SI value; ``config=False`` for a field that no config sets (it keeps its default)."""
    return dataclasses.field(default=default, metadata={"rule": rule, "scale": scale, "config": config})


def config_fields(cls: type) -> list[dataclasses.Field]:
    """The fields of an input that a config sets, in order."""
    return [f for f in dataclasses.fields(cls) if f.metadata.get("config", False)]


def _typed(value: Any, rule: Rule | None, scale: float) -> Any:
    """A checked config value as the input stores it: lists as tuples, whole numbers of an integer rule
    as int, other numbers as float times ``scale``."""
    if isinstance(rule, Maybe):
        rule = rule.rule
    if isinstance(rule, Either) and isinstance(value, str):
        return value
    if isinstance(value, (list, tuple)):
        item = rule.item if isinstance(rule, ListOf) else None
        return tuple(_typed(v, item, scale) for v in value)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return value
    if isinstance(rule, Number) and rule.integer:
        return int(value)
    return float(value) * scale if scale != 1.0 else float(value)


def _unscaled(value: Any, scale: float) -> Any:
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple)):
        return [_unscaled(v, scale) for v in value]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or scale == 1.0:
        return value
    return value / scale


def check(obj: Any, prefix: str = "") -> None:
    """Every field rule of the input ``obj`` (on its values in config units) and its ``relations()``;
    InputError naming ``prefix`` + key on the first that fails."""
    try:
        for f in config_fields(type(obj)):
            rule = f.metadata["rule"]
            if rule is not None:
                rule.check(f.name, _unscaled(getattr(obj, f.name), f.metadata["scale"]))
        relations = getattr(obj, "relations", None)
        for holds, message, keys in relations() if relations else ():
            if not holds:
                raise InputError(message, keys)
    except InputError as err:
        raise err.under(prefix) from None


def from_mapping(cls: type, mapping: Mapping[str, Any], prefix: str = "", **given: Any) -> Any:
    """The input ``cls`` from the config section ``mapping`` (values in config units, converted by each
    field's ``scale``). Keys of ``mapping`` that are not fields are left to the caller (a section may feed
    several inputs).

    Args:
        cls: the input dataclass (fields declared with ``param``).
        mapping: the config section.
        prefix: the section's dotted name + '.', for the messages (e.g. 'rub.').
        given: fields that do not come from this section (e.g. the rub case's clearance).

    Returns:
        The input; InputError naming ``prefix`` + key, the value and the rule on the first broken rule."""
    values: dict[str, Any] = {}
    for f in config_fields(cls):
        if f.name in given:
            continue
        if f.name not in mapping:
            raise InputError(f"{prefix}{f.name}: missing from the config", [f"{prefix}{f.name}"])
        rule = f.metadata["rule"]
        if rule is not None:
            try:
                rule.check(f.name, mapping[f.name])
            except InputError as err:
                raise err.under(prefix) from None
        values[f.name] = _typed(mapping[f.name], rule, f.metadata["scale"])
    try:
        return cls(**values, **given)
    except InputError as err:
        raise err.under(prefix) from None


def describe(cls: type, prefix: str = "") -> list[tuple[str, str]]:
    """(key, rule in words) of every config field of ``cls``: for help texts."""
    return [(prefix + f.name, f.metadata["rule"].describe() if f.metadata["rule"] else "")
            for f in config_fields(cls)]
