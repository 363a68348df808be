"""``exoter bag recover BAG``: a finalized bag from a recording that did not finish.

A recorder killed with SIGKILL (or a crash, or a full disk) leaves its ``.mcap`` file without
a summary and footer, and no ``metadata.yaml``. Recovery reads that file as far as it is
readable (every complete chunk: see :func:`mcap_scan.scan`), writes a new finalized MCAP file
with the same schemas, channels (QoS and type hash) and messages (log and publish times,
sequence numbers), and writes ``metadata.yaml``. The damaged file is kept beside it as
``<name>.mcap.damaged`` (the bag's metadata does not list it, so readers ignore it).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.errors import BagError
from exoter_bag.storage.mcap_scan import ScanResult, scan
from exoter_bag.storage.metadata import METADATA_FILE, BagMetadata
from exoter_bag.storage.reader import bag_folder
from exoter_bag.storage.writer import BagWriter

DAMAGED_SUFFIX = ".damaged"


@dataclass
class RecoveryReport:
    bag_dir: Path
    mcap_name: str
    metadata: BagMetadata
    already_complete: bool
    problem: str  # why the original file stopped being readable ('' if complete)
    damaged_copy: Path | None


def _find_mcap(folder: Path) -> Path:
    files = sorted(p for p in folder.glob("*.mcap") if p.is_file())
    if not files:
        raise BagError(f"{folder} holds no .mcap file: nothing to recover")
    if len(files) > 1:
        raise BagError(f"{folder} holds {len(files)} .mcap files; recover needs one")
    return files[0]


def _remove_dir(folder: Path) -> None:
    if folder.is_dir():
        for leftover in folder.iterdir():
            leftover.unlink()
        folder.rmdir()


def recover(path: str | Path) -> RecoveryReport:
    """Recover the bag at ``path`` in place; see the module docstring."""
    folder = bag_folder(Path(path))
    source = _find_mcap(folder)
    result = ScanResult()
    messages = list(scan(source, result))
    if not result.schemas and not result.channels and not messages:
        raise BagError(f"{source} holds nothing readable ({result.problem or 'empty'})")
    if result.complete and (folder / METADATA_FILE).exists():
        from exoter_bag.storage.reader import open_bag

        with open_bag(folder) as bag:
            return RecoveryReport(folder, source.name, bag.metadata, True, "", None)
    damaged = source.with_name(source.name + DAMAGED_SUFFIX)
    if damaged.exists():
        raise BagError(f"{damaged} exists: a previous recovery left it; move it away first")
    source.rename(damaged)
    (folder / METADATA_FILE).unlink(missing_ok=True)
    staging = folder.parent / f".{folder.name}.recovering"
    _remove_dir(staging)
    try:
        writer = BagWriter(staging, compression="zstd", file_name=source.name)
        channel_topic: dict[int, str] = {}
        for channel in result.channels.values():
            schema = result.schemas.get(channel.schema_id)
            if schema is None or writer.has_topic(channel.topic):
                continue
            try:
                profiles = qos_mod.parse_profiles(channel.metadata.get("offered_qos_profiles"))
            except ValueError:
                profiles = []
            writer.add_topic(channel.topic, schema.name, profiles,
                             channel.metadata.get("topic_type_hash", ""),
                             schema=(schema.encoding, schema.data))
            channel_topic[channel.id] = channel.topic
        for message in messages:
            topic = channel_topic.get(message.channel_id)
            if topic is not None:
                writer.write(topic, message.data, message.log_time, message.publish_time,
                             message.sequence)
        meta = writer.close()
        (staging / source.name).replace(source)
        (staging / METADATA_FILE).replace(folder / METADATA_FILE)
    except BaseException:
        damaged.rename(source)
        raise
    finally:
        _remove_dir(staging)
    return RecoveryReport(folder, source.name, meta, False, result.problem, damaged)
