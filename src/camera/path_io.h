#pragma once
// Camera path files. Errors come back as one line "FILE:LINE: reason" (or "FILE: reason"), never
// as exceptions.
//
// CSV (docs/formats.md "Camera paths"): header `t,px,py,pz,qx,qy,qz,qw` or
// `t,px,py,pz,qx,qy,qz,qw,fov_y`, then one keyframe per line; t in seconds, the camera-to-world
// pose in the glTF camera convention (looks down -Z, +Y up), fov_y the full vertical field of
// view in DEGREES (an empty fov_y cell: that keyframe does not set one).
//
// OSG `.path` (osgGA::AnimationPath, as osgviewer's 'z' recorder writes it): one control point
// per line, `time px py pz qx qy qz qw`, whitespace separated. OSG records the inverse view
// matrix, i.e. camera-to-world with the camera looking down its local -Z and +Y up, the same
// camera convention as ours; world coordinates are taken as given (an OSG model is usually
// Z-up, so the path fits the model it was recorded on, in whatever up axis that model uses).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "camera/camera_path.h"

namespace vfc {

// The largest camera path file readCameraPath takes: a larger one is not a path but a mistake.
inline constexpr size_t kMaxCameraPathBytes = size_t{512} << 20;
// The longest line either writer gives a keyframe: nine numbers (t, the position, the quaternion,
// fov_y) of at most 24 characters each in %.17g ("-1.2345678901234567e-308"), their separators
// and the newline. A writer of N keyframes stays within N times this (held by a test), so a
// generator can cap N at what the reader takes.
inline constexpr size_t kMaxWrittenKeyframeBytes = 9 * 24 + 8 + 1;

// Parse the text of a file; `fileName` only appears in error messages.
[[nodiscard]] std::optional<std::string> parseCsvPath(std::string_view text,
                                                      std::string_view fileName, CameraPath& out);
[[nodiscard]] std::optional<std::string> parseOsgPath(std::string_view text,
                                                      std::string_view fileName, CameraPath& out);

// CSV text that parseCsvPath reads back bit for bit (%.17g; fov_y, written in degrees, as the
// shortest text that converts back to the same radians, else to within one ulp). The fov_y
// column is written when any keyframe has one. Check pathError first: an invalid path would not
// read back. (Files are written by the app with writeFileAtomically, app/common/atomic_file.h.)
[[nodiscard]] std::string formatCsvPath(const CameraPath& path);

// The OSG text of `path` (%.17g, poses read back bit for bit by parseOsgPath). OSG has no field
// of view: the keyframes' fov_y is left out (see hasFieldOfView).
[[nodiscard]] std::string formatOsgPath(const CameraPath& path);

// The text of `path` in the format readCameraPath takes for `fileName`: OSG for `.path` (any case),
// CSV otherwise, so that a written path reads back as it was (but for the field of view, in OSG).
// Check pathError first.
[[nodiscard]] std::string formatCameraPath(const std::string& fileName, const CameraPath& path);

// Whether `fileName` is written as OSG (`.path`), and whether `path` sets a field of view, which
// that format drops: for a writer to say so.
[[nodiscard]] bool isOsgPathName(const std::string& fileName);
[[nodiscard]] bool hasFieldOfView(const CameraPath& path);

// Reads a file: `.path` (any case) as OSG, everything else as CSV. A regular file that changes
// while it is read is refused. `bytes`, when given, receives the text that was parsed (for a
// fingerprint of exactly that version: a pipe cannot be read twice).
[[nodiscard]] std::optional<std::string> readCameraPath(const std::string& fileName, CameraPath& out,
                                                        std::string* bytes = nullptr);

}  // namespace vfc
