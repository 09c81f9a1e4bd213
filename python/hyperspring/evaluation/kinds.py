"""The scene-family kinds by name: the generator class each ``kind:`` of a family file selects."""
from __future__ import annotations

from typing import Dict, Type

from .generators import ClutterAisle, CorridorTurn, Doorway, DoorwayHall, Slalom, _Kind
from .maps_kinds import Barn, MapKind
from .mover_kinds import AislePeople, DoorwayCrossing, WarehouseTraffic

__all__ = ["registry"]


def registry() -> Dict[str, Type[_Kind]]:
    """Kind name -> generator class."""
    return {"doorway": Doorway, "doorway_hall": DoorwayHall, "corridor_turn": CorridorTurn, "clutter_aisle": ClutterAisle,
            "slalom": Slalom, "map": MapKind, "barn": Barn, "aisle_people": AislePeople,
            "doorway_crossing": DoorwayCrossing, "warehouse_traffic": WarehouseTraffic}
