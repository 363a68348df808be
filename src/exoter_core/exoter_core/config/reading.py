"""The one YAML loader of the project's configuration: every file is read as a
:class:`Section`, whose typed getters name the file and the key in every error."""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import yaml


class ConfigError(ValueError):
    """A configuration file is missing, malformed or has a bad value."""


def default_config_dir() -> Path:
    """The config folder: ``$EXOTER_CONFIG_DIR``, the source tree, or the installed share dir."""
    env = os.environ.get("EXOTER_CONFIG_DIR")
    if env:
        return Path(env)
    here = Path(__file__).resolve()
    for parent in here.parents:
        if (parent / "config" / "rover.yaml").is_file():
            return parent / "config"
    try:  # colcon / ament install: share/exoter_core/config
        from ament_index_python.packages import get_package_share_directory

        return Path(get_package_share_directory("exoter_core")) / "config"
    except Exception as exc:
        raise ConfigError(
            "cannot find the config folder: set EXOTER_CONFIG_DIR or pass config_dir"
        ) from exc


def config_folder(config_dir: str | Path | None = None) -> Path:
    """``config_dir`` ('' or None: :func:`default_config_dir`), which must exist."""
    cdir = Path(config_dir).expanduser() if config_dir else default_config_dir()
    if not cdir.is_dir():
        raise ConfigError(f"config folder not found: {cdir}")
    return cdir


class Section:
    """A mapping read from one YAML file, with the key path for error messages."""

    def __init__(self, data: Any, file: str, path: str = "") -> None:
        if not isinstance(data, dict):
            where = path or "top level"
            raise ConfigError(f"{file}: {where} must be a mapping, got {type(data).__name__}")
        self.data = data
        self.file = file
        self.path = path

    def _key(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def _raw(self, key: str) -> Any:
        if key not in self.data:
            raise ConfigError(f"{self.file}: missing key '{self._key(key)}'")
        return self.data[key]

    def section(self, key: str) -> Section:
        return Section(self._raw(key), self.file, self._key(key))

    def number(
        self, key: str, lo: float | None = None, hi: float | None = None, default: Any = None
    ) -> float:
        if default is not None and key not in self.data:
            return float(default)
        value = self._raw(key)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' must be a number, got {value!r}"
            )
        value = float(value)
        if not math.isfinite(value):
            raise ConfigError(f"{self.file}: '{self._key(key)}' must be finite, got {value}")
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' = {value} outside [{lo}, {hi}]"
            )
        return value

    def integer(self, key: str, lo: int | None = None, hi: int | None = None) -> int:
        value = self._raw(key)
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' must be an integer, got {value!r}"
            )
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise ConfigError(f"{self.file}: '{self._key(key)}' = {value} outside [{lo}, {hi}]")
        return value

    def numbers(self, key: str, length: int) -> list[float]:
        value = self._raw(key)
        if not isinstance(value, list) or len(value) != length:
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' must be a list of {length} numbers"
            )
        sub = Section({str(i): v for i, v in enumerate(value)}, self.file, self._key(key))
        return [sub.number(str(i)) for i in range(length)]

    def items(self, key: str) -> list[Section]:
        value = self._raw(key)
        if not isinstance(value, list) or not value:
            raise ConfigError(f"{self.file}: '{self._key(key)}' must be a non-empty list")
        return [Section(v, self.file, f"{self._key(key)}[{i}]") for i, v in enumerate(value)]

    def string_list(self, key: str, allowed: tuple[str, ...]) -> list[str]:
        value = self._raw(key)
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise ConfigError(f"{self.file}: '{self._key(key)}' must be a list of strings")
        bad = [v for v in value if v not in allowed]
        if bad:
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' has unknown entries {bad}; "
                f"allowed {list(allowed)}"
            )
        return list(value)

    def choice(self, key: str, allowed: tuple[str, ...], default: str) -> str:
        """An optional string that must be one of ``allowed``."""
        if key not in self.data:
            return default
        value = self._raw(key)
        if not isinstance(value, str) or value not in allowed:
            raise ConfigError(f"{self.file}: {self._key(key)} must be one of {list(allowed)}, "
                              f"got {value!r}")
        return value

    def check_no_unknown(self, known: set[str]) -> None:
        unknown = sorted(set(self.data) - known)
        if unknown:
            where = f"in '{self.path}'" if self.path else "at top level"
            raise ConfigError(f"{self.file}: unknown key(s) {unknown} {where} (mistyped?)")


def read_yaml(path: Path) -> Any:
    if not path.is_file():
        raise ConfigError(f"config file not found: {path}")
    try:
        return yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML: {exc}") from exc


def load_section(path: Path) -> Section:
    """The top level of the YAML file ``path`` as a :class:`Section`."""
    return Section(read_yaml(path), str(path))
