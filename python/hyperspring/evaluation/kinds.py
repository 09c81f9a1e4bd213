"""The scene-family kinds by name: the generator class each ``kind:`` of a family file selects."""
from __future__ import annotations

from typing import Dict, Type

from .generators import ClutterAisle, CorridorTurn, Doorway, DoorwayHall, Slalom, _Kind
from .maps_kinds import Barn, Building, MapKind

__all__ = ["registry"]


def registry() -> Dict[str, Type[_Kind]]:
    """Kind name -> generator class."""
    return {"doorway": Doorway, "doorway_hall": DoorwayHall, "corridor_turn": CorridorTurn, "clutter_aisle": ClutterAisle,
            "slalom": Slalom, "map": MapKind, "building": Building, "barn": Barn}
