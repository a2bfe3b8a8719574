"""Command-line plumbing shared by the stage CLIs: the parser and its help format, flags built from a
config dataclass, ``--setting``, output paths, the rich console, KEY=VALUE pairs, comma-separated
lists and command groups.

The conventions every subcommand follows, each defined once here:

* startup: this module and the stage ``cli`` modules import no JAX, MJX, numpy or rich, so
  ``specloco --help`` is quick; a subcommand whose flags need a heavy module (a config dataclass
  that lives beside JAX code) adds them on first use (``add_command(..., arguments=...)``), after
  the version check;
* ``--help`` shows every default (:class:`HelpFormatter`), and descriptions and epilogs as written;
* ``--setting`` takes every spelling :meth:`specloco.vocab.Setting.parse` knows and gives a parsed
  :class:`~specloco.vocab.Setting` (:func:`setting`): the one place a command-line setting is parsed;
* an error about a config field given by its flag names the flag (:func:`name_flags`);
* the folders on the way to an output are created if missing, a file in the way is an error
  (:func:`output_path`); an input folder must exist (:func:`input_dir`);
* rich output is not cut to 80 columns when it goes to a pipe or a file (:func:`console`).

A stage's ``cli`` module names the config fields it exposes once (:class:`ConfigFlags`): a flag's
type comes from the field's annotation and the default that ``--help`` shows from the dataclass (or
its presets), so every default is written in one place, the config.

Why argparse and not tyro: the CLIs keep their flag names (``--steps`` for ``num_timesteps``,
``--no-video`` for ``video``), their subcommand layout across stage modules, argparse's usage
errors, and their own typed errors (exit 2 with the message) for list and ``KEY=VALUE`` values,
which are converted after parsing.
"""

from __future__ import annotations

import argparse
import dataclasses
import inspect
import os
import re
import types
import typing
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, Literal, Union, get_args, get_origin

from specloco.errors import SpeclocoError
from specloco.vocab import Setting, SettingError

_MISSING = dataclasses.MISSING


class UsageError(SpeclocoError):
    """A command-line value the command cannot use (a missing input folder, an output whose parent
    folder does not exist); the message names the flag and the value. Exit 2."""


class HelpFormatter(argparse.HelpFormatter):
    """The help format of every command: a one-paragraph description or epilog is wrapped, one of
    several lines (examples) is kept as written; each option's default is appended as ``(default X)``
    unless its help names it already (a switch, an unset default and an empty repeatable list show
    none)."""

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        if "\n" in text.strip("\n"):
            return "".join(indent + line for line in text.splitlines(keepends=True))
        return super()._fill_text(text, width, indent)

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        default = action.default
        shown = (action.option_strings or action.nargs in (argparse.OPTIONAL, argparse.ZERO_OR_MORE))
        if (not shown or "default" in text or default is None or default is argparse.SUPPRESS
                or isinstance(default, bool) or (isinstance(default, (list, tuple)) and not default)):
            return text
        return f"{text} (default %(default)s)" if text else "default %(default)s"


class Parser(argparse.ArgumentParser):
    """The parser of ``specloco`` and of every subcommand (argparse gives subparsers their parent's
    class): :class:`HelpFormatter`, and arguments that may be added on first use.

    Args:
      arguments: adds the command's arguments when the command is parsed or its help or usage is
        shown, not when the parser is built: for flags whose defaults come from a module that loads
        JAX or MJX. The installed versions are checked (:func:`specloco.versions.require_supported`)
        before it runs.
    """

    def __init__(self, *args: Any, arguments: Callable[[argparse.ArgumentParser], None] | None = None,
                 **kwargs: Any) -> None:
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)
        self._add_later = arguments

    def _complete(self) -> None:
        if self._add_later is not None:
            from specloco.versions import require_supported

            require_supported()
            add, self._add_later = self._add_later, None
            add(self)

    def parse_known_args(self, args=None, namespace=None):  # argparse calls it for a subcommand's words too
        self._complete()
        return super().parse_known_args(args, namespace)

    def format_usage(self) -> str:
        self._complete()
        return super().format_usage()

    def format_help(self) -> str:
        self._complete()
        return super().format_help()


@dataclasses.dataclass(frozen=True)
class Flag:
    """How one config field appears on the command line.

    Attributes:
      help: the help text; ``--help`` appends the field's default.
      flag: the option (default: ``--`` and the field name in kebab case; ``--no-...`` for a bool
        field that defaults to true).
      metavar: the value's name in ``--help`` (default: the option's, upper case).
      choices: the values argparse accepts.
      parse: converts the given text (the list of texts with ``repeat``) after parsing, raising the
        stage's typed error; needed for a field that is not a bool, number, text, ``Literal`` or
        tuple of numbers or text. Tuples are read from comma-separated text by default.
      repeat: the flag may be given several times (``tuple[str, ...]`` fields get the tuple of them).
      type: argparse's conversion of the text (a bad value is a usage error naming the flag), e.g.
        :func:`setting`; its result is the field's value.
    """

    help: str = ""
    flag: str | None = None
    metavar: str | None = None
    choices: Sequence[str] | None = None
    parse: Callable[[Any], Any] | None = None
    repeat: bool = False
    type: Callable[[str], Any] | None = None


@dataclasses.dataclass(frozen=True)
class ConfigFlags:
    """The command-line flags of some fields of a config dataclass.

    Every flag's argparse default is None (not given); :meth:`values` returns the given fields only,
    so the config's own default (or the preset's) applies to the others.

    Attributes:
      config: the config dataclass.
      flags: field name -> its :class:`Flag` (or only its help text), in ``--help`` order.
      error: the stage's typed error, raised for a bad comma-separated list.
      presets: label -> config instance whose values ``--help`` shows as the defaults (e.g. the
        training presets); None: the dataclass's own defaults.
    """

    config: type
    flags: Mapping[str, Flag | str]
    error: type[Exception] = SpeclocoError
    presets: Mapping[str, Any] | None = None

    def add_to(self, parser: argparse.ArgumentParser, *names: str) -> None:
        """Add the flags of ``names`` (default: all) to ``parser``, under their field names."""
        hints = typing.get_type_hints(self.config)
        for name in names or tuple(self.flags):
            spec, kind, default = self._flag(name), _optional_of(hints[name]), self._default(name)
            if kind is bool:
                parser.add_argument(self._bool_option(name), dest=name, action="store_const",
                                    const=default is not True, default=None, help=spec.help)
                continue
            option = self._option(name)
            choices = spec.choices or (get_args(kind) if get_origin(kind) is Literal else None)
            shown = self._shown_default(name)
            kw: dict[str, Any] = {
                "dest": name, "default": None, "required": default is _MISSING, "choices": choices,
                "help": f"{spec.help} ({shown})" if spec.help and shown else spec.help or shown or None,
                "metavar": spec.metavar or (None if choices else option[2:].replace("-", "_").upper())}
            if spec.repeat:
                kw["action"] = "append"
            elif spec.type is not None:
                kw["type"] = spec.type
            elif spec.parse is None and kind in (int, float):
                kw["type"] = kind
            elif spec.parse is None and kind is not str and not choices and _item_of(kind) is None:
                raise TypeError(f"{self.config.__name__}.{name}: a {kind} field needs Flag(parse=...)")
            parser.add_argument(option, **kw)

    def values(self, args: argparse.Namespace) -> dict[str, Any]:
        """The fields given on the command line (field name -> value, converted); a flag this command
        does not have counts as not given. The given fields' flags are noted in ``args`` for
        :func:`name_flags`."""
        hints = typing.get_type_hints(self.config)
        out: dict[str, Any] = {}
        for name in self.flags:
            raw = getattr(args, name, None)
            if raw is None:
                continue
            vars(args).setdefault(_GIVEN, {})[name] = self._option(name)
            spec, item = self._flag(name), _item_of(_optional_of(hints[name]))
            if spec.parse is not None:
                out[name] = spec.parse(raw)
            elif spec.repeat:
                out[name] = tuple(raw)
            elif spec.type is not None:
                out[name] = raw
            elif item is not None:
                out[name] = _parse_list(raw, self._option(name), item, error=self.error)
            else:
                out[name] = raw
        return out

    def argv(self, config: Any) -> list[str]:
        """The command-line flags that give ``config`` (an instance of the config class) its values where
        they differ from the class defaults (a reproducing command line)."""
        out: list[str] = []
        for name in self.flags:
            value, default = getattr(config, name), self._default(name)
            if value == default:
                continue
            if isinstance(value, bool):
                out.append(self._bool_option(name))
            else:
                out += [self._option(name), _text(value).replace("%%", "%")]
        return out

    def _bool_option(self, name: str) -> str:
        """``--name`` sets a false-by-default field, ``--no-name`` clears a true-by-default one."""
        spec = self._flag(name)
        return spec.flag or ("--" if self._default(name) is not True else "--no-") + name.replace("_", "-")

    def _flag(self, name: str) -> Flag:
        spec = self.flags[name]
        return spec if isinstance(spec, Flag) else Flag(spec)

    def _option(self, name: str) -> str:
        return self._flag(name).flag or "--" + name.replace("_", "-")

    def _default(self, name: str) -> Any:
        field = next(f for f in dataclasses.fields(self.config) if f.name == name)
        return field.default_factory() if field.default_factory is not _MISSING else field.default

    def _shown_default(self, name: str) -> str:
        """``default X`` (``default: smoke X, paper Y`` where the presets differ); "" for no default."""
        if self.presets is None:
            text = _text(self._default(name))
            return f"default {text}" if text else ""
        shown = {label: _text(getattr(p, name)) for label, p in self.presets.items()}
        if len(set(shown.values())) == 1:
            text = next(iter(shown.values()))
            return f"default {text}" if text else ""
        return "default: " + ", ".join(f"{label} {text or '-'}" for label, text in shown.items())


def _optional_of(kind: Any) -> Any:
    """``X`` for ``X | None``, else ``kind``."""
    members = [k for k in get_args(kind) if k is not type(None)]
    return members[0] if get_origin(kind) in (Union, types.UnionType) and len(members) == 1 else kind


def _item_of(kind: Any) -> Any:
    """``X`` for ``tuple[X, ...]`` with X a number or text, else None."""
    args = get_args(kind)
    ok = get_origin(kind) is tuple and len(args) == 2 and args[1] is Ellipsis and args[0] in (int, float, str)
    return args[0] if ok else None


def _text(value: Any) -> str:
    """A default as ``--help`` shows it ("" for none); ``%`` doubled for argparse."""
    if value is _MISSING or value is None or isinstance(value, Mapping):
        return ""
    if isinstance(value, (tuple, list)):
        return ",".join(_text(v) for v in value)
    return (f"{value:g}" if isinstance(value, float) else str(value)).replace("%", "%%")


def _parse_list(text: str, flag: str, convert: Callable[[str], Any], *, error: type[Exception]) -> tuple:
    """``"0.3,0.5"`` -> (0.3, 0.5) with ``convert`` per item (``int``, ``float`` or ``str``).

    Raises:
      error: "``flag``: ``item`` is not a number" (or an integer) for a bad item, or an empty list.
    """
    kind = {int: "an integer", float: "a number"}.get(convert, "valid")
    out = []
    for t in (t.strip() for t in str(text).split(",")):
        if not t:
            continue
        try:
            out.append(convert(t))
        except ValueError:
            raise error(f"{flag}: {t!r} is not {kind} (in {text!r})") from None
    if not out:
        raise error(f"{flag}: give at least one value, comma-separated")
    return tuple(out)


def parse_pairs(items: Iterable[str], flag: str, *, error: type[Exception], what: str = "KEY=VALUE",
                value: Callable[[str], Any] = str) -> dict[str, Any]:
    """``["a=1", "b.c=x"]`` -> ``{"a": value("1"), "b.c": value("x")}`` (keys stripped; a later key wins).

    Raises:
      error: "``flag`` expects ``what``, got ``item``" for an item without ``=`` or key, or whose
        value ``value`` rejects with a ValueError.
    """
    out: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        try:
            if not sep or not key.strip():
                raise ValueError(item)
            out[key.strip()] = value(text)
        except ValueError:
            raise error(f"{flag} expects {what}, got {item!r}") from None
    return out


def yaml_value(text: str) -> Any:
    """A value written in YAML (number, true/false, null, list, mapping, text); text that is not
    valid YAML stays text, and ``1e-4`` is a number (YAML 1.1 reads it as text)."""
    import yaml

    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        return text
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            pass
    return value


def add_command(subparsers, name: str, func: Callable[[argparse.Namespace], int], help: str,
                **options: Any) -> argparse.ArgumentParser:
    """Subcommand ``name`` that runs ``func(args)``; its ``--help`` description is ``func``'s docstring
    (as one paragraph). ``options`` go to the :class:`Parser` (``epilog``, ``arguments``, ...)."""
    doc = inspect.getdoc(func)
    parser = subparsers.add_parser(name, help=help, description=doc and " ".join(doc.split()), **options)
    parser.set_defaults(func=func)
    return parser


def command_group(subparsers, name: str, help: str, dest: str, metavar: str = "COMMAND"):
    """A command of subcommands (add them to the returned subparsers); alone it prints its help, exit 2."""
    parser = subparsers.add_parser(name, help=help)
    parser.set_defaults(func=lambda args: (parser.print_help(), 2)[1])
    return parser.add_subparsers(dest=dest, metavar=metavar)


# ------------------------------------------------------------------------------------------------
# --setting

SETTING_METAVAR = "ga|mg"
SETTING_HELP = "ga (gait-agnostic, also gait_agnostic) or mg (gait-aware, also gait_aware)"


def setting(text: str) -> Setting:
    """argparse type of every ``--setting``: :class:`~specloco.vocab.Setting` ``GA`` or ``MG`` (equal to
    ``"ga"``/``"mg"``) for any spelling :meth:`specloco.vocab.Setting.parse` accepts (``gait_agnostic``,
    ``gait-aware``, ``MG``, ...). The commands pass it on as parsed; nothing after them parses it again."""
    try:
        return Setting.parse(text)
    except SettingError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def settings_or_both(text: str) -> tuple[Setting, ...]:
    """argparse type of a ``--setting`` that also takes ``both``: the settings as a tuple."""
    return tuple(Setting) if text.strip().lower() == "both" else (setting(text),)


def setting_flag(help: str = SETTING_HELP, **options: Any) -> Flag:
    """The :class:`Flag` of a config's ``setting`` field."""
    return Flag(help, type=setting, metavar=SETTING_METAVAR, **options)


def add_setting(parser: argparse.ArgumentParser, help: str = SETTING_HELP, **options: Any) -> None:
    """Add ``--setting`` (``default``, ``required``, ... as argparse takes them) to ``parser``."""
    parser.add_argument("--setting", type=setting, metavar=SETTING_METAVAR, help=help, **options)


# ------------------------------------------------------------------------------------------------
# errors in the user's words

_GIVEN = "_specloco_given_flags"


def name_flags(message: str, args: argparse.Namespace | None) -> str:
    """``message`` with a config field the command line gave by its flag named as the flag:
    ``training config num_timesteps=-5: must be ...`` and ``num_timesteps must be ..., got -5``
    read ``--steps -5: must be ...``; a message that starts with the field's name starts with the
    flag. Fields set otherwise (a preset, ``--set``) keep their names."""
    given: dict[str, str] = vars(args).get(_GIVEN, {}) if args is not None else {}
    for name, flag in given.items():
        names = f"(?:{re.escape(name)}|{re.escape(flag)})"
        found = re.match(rf"(?:[\w ]*config )?{names}=(.+?): (.+)\Z", message, re.S)
        if found:
            return f"{flag} {found[1]}: {found[2]}"
        found = re.match(rf"{names} (must .+?), got (.+)\Z", message, re.S)
        if found:
            return f"{flag} {found[2]}: {found[1]}"
        if re.match(rf"{re.escape(name)}\b(?!-)", message):
            return flag + message[len(name):]
    return message


# ------------------------------------------------------------------------------------------------
# paths


def output_path(path: str | os.PathLike, flag: str, *, folder: bool = False) -> Path:
    """Check an output path the one way every command does: the folders on the way to it are created
    when missing (``--out runs/x`` works in a fresh clone, as every example writes it); a folder output
    itself is created by its command (which may refuse one that holds a run already).

    Raises:
      UsageError: something that is not a folder is in the way.
    """
    out = Path(path).expanduser()
    leaf = out if folder else out.parent
    blocker = next((p for p in (leaf, *leaf.parents) if p.exists()), None)
    if blocker is not None and not blocker.is_dir():
        raise UsageError(f"{flag} {path}: {blocker} is not a folder")
    (leaf.parent if folder else leaf).mkdir(parents=True, exist_ok=True)
    return out


def input_dir(path: str | os.PathLike, flag: str) -> Path:
    """An input folder, which must exist.

    Raises:
      UsageError: it does not exist or is not a folder.
    """
    p = Path(path).expanduser()
    if not p.is_dir():
        raise UsageError(f"{flag} {path}: {'not a folder' if p.exists() else 'no such folder'}")
    return p


# ------------------------------------------------------------------------------------------------
# rich output

PIPE_WIDTH = 1000
"""Columns of rich output that goes to a pipe or a file (not a terminal, no ``COLUMNS`` set): wide
enough that no table is cut or folded (rich's own default there is 80)."""


def console(*, stderr: bool = False):
    """The rich console every command prints through (no highlighting; :data:`PIPE_WIDTH` columns
    when not writing to a terminal)."""
    from rich.console import Console

    out = Console(highlight=False, stderr=stderr)
    if not out.is_terminal and "COLUMNS" not in os.environ:
        out = Console(highlight=False, stderr=stderr, width=PIPE_WIDTH)
    return out
