"""``metadata.yaml``: rosbag2's description of a bag (format version 9, as ROS 2 Jazzy's
``ros2 bag`` writes and reads it). ROS-free.

Layout (keys in the order rosbag2 emits them)::

    rosbag2_bagfile_information:
      version: 9
      storage_identifier: mcap
      duration: {nanoseconds: N}
      starting_time: {nanoseconds_since_epoch: N}
      message_count: N
      topics_with_message_count:
        - topic_metadata: {name, type, serialization_format: cdr,
                           offered_qos_profiles: [profiles], type_description_hash}
          message_count: N
      compression_format: ""        # MCAP chunk compression is internal to the file
      compression_mode: ""
      relative_file_paths: [NAME_0.mcap]
      files:
        - {path, starting_time: {nanoseconds_since_epoch}, duration: {nanoseconds},
           message_count}
      custom_data: ~
      ros_distro: jazzy
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.errors import BagError

METADATA_FILE = "metadata.yaml"
VERSION = 9
ROS_DISTRO = "jazzy"
TOP_KEY = "rosbag2_bagfile_information"


@dataclass
class TopicInfo:
    """One topic of a bag."""

    name: str
    type: str
    message_count: int = 0
    serialization_format: str = "cdr"
    offered_qos_profiles: list[dict[str, Any]] = field(default_factory=list)
    type_description_hash: str = ""


@dataclass
class BagMetadata:
    """What metadata.yaml says about a bag (times in ns of the bag's log-time base)."""

    storage_identifier: str
    relative_file_paths: list[str]
    starting_time_ns: int
    duration_ns: int
    message_count: int
    topics: list[TopicInfo]
    compression_format: str = ""
    compression_mode: str = ""
    ros_distro: str = ROS_DISTRO
    version: int = VERSION
    custom_data: dict[str, str] | None = None

    @property
    def end_time_ns(self) -> int:
        return self.starting_time_ns + self.duration_ns

    def topic(self, name: str) -> TopicInfo | None:
        return next((t for t in self.topics if t.name == name), None)

    def to_dict(self) -> dict[str, Any]:
        files = [{"path": path,
                  "starting_time": {"nanoseconds_since_epoch": self.starting_time_ns},
                  "duration": {"nanoseconds": self.duration_ns},
                  "message_count": self.message_count} for path in self.relative_file_paths]
        return {
            "version": self.version,
            "storage_identifier": self.storage_identifier,
            "duration": {"nanoseconds": self.duration_ns},
            "starting_time": {"nanoseconds_since_epoch": self.starting_time_ns},
            "message_count": self.message_count,
            "topics_with_message_count": [
                {"topic_metadata": {
                    "name": t.name, "type": t.type,
                    "serialization_format": t.serialization_format,
                    "offered_qos_profiles": t.offered_qos_profiles,
                    "type_description_hash": t.type_description_hash},
                 "message_count": t.message_count} for t in self.topics],
            "compression_format": self.compression_format,
            "compression_mode": self.compression_mode,
            "relative_file_paths": list(self.relative_file_paths),
            "files": files,
            "custom_data": self.custom_data,
            "ros_distro": self.ros_distro,
        }


class _RosbagDumper(yaml.SafeDumper):
    """Block style with sequences indented under their key, as yaml-cpp writes them."""

    def increase_indent(self, flow: bool = False, indentless: bool = False) -> None:
        super().increase_indent(flow, False)


def _represent_str(dumper: yaml.SafeDumper, value: str) -> yaml.Node:
    if value == "":
        return dumper.represent_scalar("tag:yaml.org,2002:str", "", style='"')
    return dumper.represent_str(value)


_RosbagDumper.add_representer(str, _represent_str)
_RosbagDumper.add_representer(
    type(None), lambda dumper, _: dumper.represent_scalar("tag:yaml.org,2002:null", "~"))


def dump_yaml(data: Any) -> str:
    return yaml.dump(data, Dumper=_RosbagDumper, sort_keys=False, default_flow_style=False,
                     allow_unicode=True, width=100)


def metadata_text(meta: BagMetadata) -> str:
    """The text of metadata.yaml."""
    return dump_yaml({TOP_KEY: meta.to_dict()})


def write_metadata(bag_dir: Path, meta: BagMetadata) -> Path:
    """Write ``bag_dir/metadata.yaml`` atomically (a temporary file, then a rename)."""
    path = bag_dir / METADATA_FILE
    tmp = path.with_suffix(".yaml.tmp")
    tmp.write_text(metadata_text(meta), encoding="utf-8")
    tmp.replace(path)
    return path


def _get(mapping: Any, key: str, kind: type | tuple[type, ...], where: str) -> Any:
    if not isinstance(mapping, dict) or key not in mapping:
        raise BagError(f"{where}: no '{key}'")
    value = mapping[key]
    if not isinstance(value, kind) or isinstance(value, bool) and kind is int:
        raise BagError(f"{where}: '{key}' is not a {getattr(kind, '__name__', kind)}")
    return value


def read_metadata(bag_dir: Path) -> BagMetadata:
    """Parse ``bag_dir/metadata.yaml``; BagError naming the problem if it is not a bag's."""
    path = bag_dir / METADATA_FILE
    where = str(path)
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError as exc:
        raise BagError(f"{bag_dir} has no {METADATA_FILE} (an unfinished recording? "
                       f"'exoter bag recover {bag_dir}' rebuilds it)") from exc
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise BagError(f"{where} is not readable YAML: {str(exc).splitlines()[0]}") from exc
    info = _get(doc, TOP_KEY, dict, where)
    version = _get(info, "version", int, where)
    files = _get(info, "relative_file_paths", list, where)
    topics = []
    for i, entry in enumerate(_get(info, "topics_with_message_count", list, where)):
        tw = f"{where}: topic {i}"
        tm = _get(entry, "topic_metadata", dict, tw)
        try:
            profiles = qos_mod.parse_profiles(tm.get("offered_qos_profiles"))
        except ValueError as exc:
            raise BagError(f"{tw}: {exc}") from exc
        topics.append(TopicInfo(
            name=_get(tm, "name", str, tw), type=_get(tm, "type", str, tw),
            message_count=_get(entry, "message_count", int, tw),
            serialization_format=str(tm.get("serialization_format", "cdr")),
            offered_qos_profiles=profiles,
            type_description_hash=str(tm.get("type_description_hash", "") or "")))
    return BagMetadata(
        storage_identifier=_get(info, "storage_identifier", str, where),
        relative_file_paths=[str(f) for f in files],
        starting_time_ns=_get(_get(info, "starting_time", dict, where),
                              "nanoseconds_since_epoch", int, where),
        duration_ns=_get(_get(info, "duration", dict, where), "nanoseconds", int, where),
        message_count=_get(info, "message_count", int, where),
        topics=topics,
        compression_format=str(info.get("compression_format", "") or ""),
        compression_mode=str(info.get("compression_mode", "") or ""),
        ros_distro=str(info.get("ros_distro", "") or ""),
        version=version,
        custom_data=info.get("custom_data") or None,
    )
