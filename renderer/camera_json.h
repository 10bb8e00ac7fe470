#pragma once
// Cameras as JSON with VTK's field names, so a view can be reproduced in VTK or ParaView:
// {"position": [x,y,z], "focal_point": [...], "view_up": [...], "view_angle": degrees,
//  "parallel_projection": bool, "parallel_scale": mm, "clipping_range": [near, far],
//  "image_size": [w, h]}. World millimetres in the volume's frame.
#include <string>

#include "renderer/camera.h"

namespace tc {

std::string cameraToJson(const Camera& c);
// Throws InputError naming `source` and the field. Fields absent from the text keep the
// values of `defaults` (the fitted camera), so a file may give only position and focal point.
// `hasClippingRange` tells whether the file gave near/far (else the caller fits them to the scene).
Camera cameraFromJson(const std::string& text, const std::string& source, const Camera& defaults,
                      bool* hasClippingRange = nullptr);

Camera readCamera(const std::string& path, const Camera& defaults, bool* hasClippingRange = nullptr);
void writeCamera(const std::string& path, const Camera& c);

}  // namespace tc
