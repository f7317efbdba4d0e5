// An OBJ brings no camera and no lights: these frame its bounding box and light it.
#pragma once

#include "scene/load.h"
#include "scene/scene.h"

namespace luz {

// Sets scene.camera, scene.lights, scene.ambient and scene.background (see
// docs/scene-format.md, "OBJ and MTL"): `up` is the model's up axis; the camera looks at the
// centre of the bounding box from the front-right and above (the direction (0.5, 0.35, 1) from
// the centre with +Y up; (0.5, −1, 0.35) with +Z up, whose front is −Y: about 27° to the right
// and 17° up either way), 40° vertical field of view at width×height (0: 640×480), far enough
// that the bounding sphere fits both the vertical and the horizontal field with 10 % to spare;
// a key light above-left of the camera and a dimmer fill light right of it, both at the
// camera's distance; ambient 0.1.
void frame_obj_scene(Scene& scene, UpAxis up, int width, int height);

}  // namespace luz
