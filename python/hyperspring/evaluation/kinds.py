"""The scene-family kinds by name: the generator class each ``kind:`` of a family file selects.

A new kind is a class derived from :data:`SceneKind` (its ``PARAMS`` and ``build``) and
one :func:`register_kind` line; the built-ins are registered below."""
from __future__ import annotations

from typing import Dict, Type

from .generators import ClutterAisle, CorridorTurn, Doorway, DoorwayHall, Slalom, _Kind
from .maps_kinds import Barn, Building, MapKind
from .mover_kinds import AislePeople, DoorwayCrossing, WarehouseTraffic

__all__ = ["SceneKind", "register_kind", "registry"]

SceneKind = _Kind  # the base a scene kind derives from: PARAMS (name -> ParamSpec) and build()
_KINDS: Dict[str, Type[_Kind]] = {}


def register_kind(name: str, kind: Type[_Kind]) -> Type[_Kind]:
    """Makes ``kind`` selectable as ``kind: <name>`` in family files; returns it (usable as a
    decorator's body). ValueError for an empty or taken name or a class that is no scene kind."""
    if not isinstance(name, str) or not name:
        raise ValueError(f"register_kind: name must be a non-empty string, got {name!r}")
    if name in _KINDS:
        raise ValueError(f"register_kind: scene kind '{name}' is already registered")
    if not (isinstance(kind, type) and issubclass(kind, _Kind)):
        raise ValueError(f"register_kind: '{name}' must be a scene kind class (with PARAMS and build), got {kind!r}")
    _KINDS[name] = kind
    return kind


for _name, _kind in (("doorway", Doorway), ("doorway_hall", DoorwayHall), ("corridor_turn", CorridorTurn),
                     ("clutter_aisle", ClutterAisle), ("slalom", Slalom), ("map", MapKind), ("building", Building),
                     ("barn", Barn), ("aisle_people", AislePeople), ("doorway_crossing", DoorwayCrossing),
                     ("warehouse_traffic", WarehouseTraffic)):
    register_kind(_name, _kind)


def registry() -> Dict[str, Type[_Kind]]:
    """Kind name -> generator class, in registration order (the built-ins first)."""
    return dict(_KINDS)
