// Contact regions: the convex patch in the separating plane through which two objects in
// contact can push on each other (input to the static equilibrium analysis, core/sea.h).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/contacts.h"
#include "core/geometry.h"

namespace supportbench {

// What the region of a pair looks like: a face on a face gives a polygon, an edge on a face
// or a cylinder's side a segment, a sphere or a corner a point.
enum class RegionKind { kPolygon, kSegment, kPoint };
// "polygon", "segment", "point".
const char* RegionKindName(RegionKind kind);

struct RegionOptions {
  // A box face or edge, a cylinder cap or side touches the plane as a whole when its points
  // vary by at most this along the normal, metres (else the next lower feature does); also
  // the half-width of the strip around a segment or point part when intersecting.
  double band_m = 0.002;
  // Segments per circle for cylinder caps.
  int polygon_sides = 8;
  // Throws std::invalid_argument naming the bad field and value.
  void Validate() const;
};

// The contact region of one pair, in the world frame.
struct ContactRegion {
  int contact = 0;  // index into the contact list
  int a = 0;        // scene indices, as in the Contact
  int b = 0;
  RegionKind kind = RegionKind::kPoint;
  // Convex polygon vertices (counter-clockwise about normal_W), segment end points or one
  // point; all in the separating plane, world frame.
  std::vector<Eigen::Vector3d> vertices_W;
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();  // from a toward b, unit
  double area_m2 = 0;                                   // polygon area (0 for segments and points)
  double length_m = 0;  // segment length (0 for polygons' and points')
  bool valid = true;    // false: degenerate input (NaN, zero-size shape): skip the pair
  std::string warning;  // why the region is not valid, or a note (empty when all is well)
};

// Region of one contact: each shape's part that touches the plane (a box's face, edge or
// corner, a sphere's support point, a cylinder's cap disc, side line or rim point),
// projected into the plane, and the two intersected (CGAL hulls; a segment or point is
// clipped against a strip of half-width band_m around the other part). When the parts do
// not overlap in the plane (a gap pair seen sideways), the region is the midpoint of the
// witness points. Never throws on geometry: a degenerate pair comes back with valid = false.
ContactRegion ComputeContactRegion(const Scene& scene, const Contact& contact, int contact_index,
                                   const RegionOptions& options);

// Regions of every contact, in contact order.
std::vector<ContactRegion> ComputeContactRegions(const Scene& scene,
                                                 const std::vector<Contact>& contacts,
                                                 const RegionOptions& options);

}  // namespace supportbench
