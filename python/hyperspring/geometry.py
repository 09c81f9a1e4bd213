"""Geometry: exact obstacle shapes, the clearances of the carried rectangle, path utilities and
the collision certificate (C++ ``hyperspring/geometry``). SI units: metres, radians."""
from ._core import (CertificateResult, CertificateSettings, Circle, ConvexPolygon, FormationCertificateResult,
                    HeadingRule, Obstacles, arc_length, certify_formation, certify_path, inflate, make_box,
                    path_headings, polygon_signed_distance, rectangle_circle_clearance, rectangle_point_clearance,
                    rectangle_polygon_clearance, resample_polyline, segment_free, to_obstacles, unwrap_angles)

__all__ = ["CertificateResult", "CertificateSettings", "Circle", "ConvexPolygon", "FormationCertificateResult",
           "HeadingRule", "Obstacles", "arc_length", "certify_formation", "certify_path", "inflate", "make_box",
           "path_headings", "polygon_signed_distance", "rectangle_circle_clearance", "rectangle_point_clearance",
           "rectangle_polygon_clearance", "resample_polyline", "segment_free", "to_obstacles", "unwrap_angles"]
