#pragma once
// The office_desk workstation as a scene, for generators that furnish a room with several (office_room).
#include "explore/core/rng.h"
#include "explore/world/generators/scene3d.h"

namespace explore::scene3d {

/// One workstation (desk, monitors, lamp, clutter, chair, floor items) drawn with office_desk's default
/// parameters, built around the origin on the floor and turned by a random yaw.
Scene office_desk_workstation(Rng& rng);

}  // namespace explore::scene3d
