"""specloco's Barkour vB robot: the bundled MJCF, its constants and the loader.

Joint/actuator 12-vectors follow the reference order (abduction, hip, knee) x (front_left, hind_left,
front_right, hind_right); per-foot 4-vectors (contacts etc.) follow ``FEET = (FL, FR, HL, HR)``.
"""

from specloco.robot import constants
from specloco.robot.model import (
    RobotModelError,
    default_model_path,
    foot_geom_ids,
    foot_site_ids,
    home_key_id,
    leg_length,
    load_model,
    model_hash,
    model_info,
)

__all__ = [
    "RobotModelError",
    "constants",
    "default_model_path",
    "foot_geom_ids",
    "foot_site_ids",
    "home_key_id",
    "leg_length",
    "load_model",
    "model_hash",
    "model_info",
]
