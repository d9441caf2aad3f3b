#pragma once
// Internal (not installed): an Embree 3 scene of one triangle mesh, shared by the bone-heat visibility test
// (bone_heat.cpp) and the ray caster (mesh_raycast.cpp), so the mesh → Embree conversion exists once.
// Vertices are stored in float RELATIVE to `origin` (a point near the mesh, e.g. its bounding-box centre),
// which keeps float precision where the rays are; callers subtract `origin` from their ray origins.
#include <embree3/rtcore.h>

#include <functional>

#include "zoo/mesh.h"

namespace zoo::detail {

class EmbreeScene {
 public:
  /// Builds the scene (robust flag, medium build quality). `configure`, if given, is called with the
  /// geometry before it is committed (to install filter functions / user data). ok() is false if Embree
  /// could not start or ran out of memory; the scene must not be used then.
  EmbreeScene(const Points& V, const Triangles& F, const Vec3& origin,
              const std::function<void(RTCGeometry)>& configure = {})
      : origin_(origin) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) return;
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), static_cast<size_t>(V.rows())));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(unsigned), static_cast<size_t>(F.rows())));
    if (!vb || !ib) {
      rtcReleaseGeometry(g);
      return;
    }
    for (Eigen::Index i = 0; i < V.rows(); ++i)
      for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(V(i, k) - origin_[k]);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) ib[3 * f + k] = static_cast<unsigned>(F(f, k));
    if (configure) configure(g);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
    ok_ = rtcGetDeviceError(device_) == RTC_ERROR_NONE;
  }
  ~EmbreeScene() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  bool ok() const { return ok_; }
  RTCScene scene() const { return scene_; }
  const Vec3& origin() const { return origin_; }

 private:
  Vec3 origin_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  bool ok_ = false;
};

}  // namespace zoo::detail
