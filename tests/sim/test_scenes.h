// Hand-built physical scenes for the sim tests: each names the ground truth physics gives.
#pragma once

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "core/geometry.h"
#include "core/graph.h"

namespace supportbench::testing {

inline Object MakeBox(const std::string& id, double sx, double sy, double sz, double x, double y,
                      double z, double mass_kg, double friction = 0.6) {
  Object o;
  o.id = id;
  o.shape = Box{Eigen::Vector3d(sx, sy, sz)};
  o.position_WB = Eigen::Vector3d(x, y, z);
  o.mass_kg = mass_kg;
  o.friction = friction;
  return o;
}

// A static table whose top face is z = 0.
inline Object MakeTable(double sx = 1.0, double sy = 1.0) {
  Object t = MakeBox("table", sx, sy, 0.04, 0, 0, -0.02, 0, 0.6);
  t.is_static = true;
  return t;
}

inline Scene Stack3() {
  Scene s;
  s.name = "stack3";
  s.objects = {MakeTable(), MakeBox("A", 0.2, 0.2, 0.1, 0, 0, 0.05, 1.0),
               MakeBox("B", 0.15, 0.15, 0.1, 0, 0, 0.15, 0.5),
               MakeBox("C", 0.1, 0.1, 0.1, 0, 0, 0.25, 0.3)};
  return s;
}

// Stack3 with a 0.1 mm sphere of default mass beside it, "grain" (index 4): Bullet takes it;
// MuJoCo's compiler refuses its principal moment (~8e-18 kg m^2, below mjMINVAL).
inline Scene Stack3WithGrain() {
  Scene s = Stack3();
  Object grain;
  grain.id = "grain";
  grain.shape = Sphere{1e-4};
  grain.mass_kg = kDefaultDensity * ShapeVolume(grain.shape);
  grain.position_WB = Eigen::Vector3d(0.3, 0.3, 1e-4);
  s.objects.push_back(grain);
  return s;
}

// `o` at p_S in the frame of a slab turned by R_WS about its origin p_WSo, turned with it.
inline Object OnSlab(Object o, const Eigen::Quaterniond& R_WS, const Eigen::Vector3d& p_WSo,
                     const Eigen::Vector3d& p_S) {
  o.position_WB = p_WSo + R_WS * p_S;
  o.orientation_WB = R_WS;
  return o;
}

// A box B (index 1) on the low end of a static slab (index 0) tilted 10 degrees about y,
// pair friction 0.171 just under tan 10 deg = 0.176, held by a static post P (index 2)
// downhill: without P it slides off slowly (0.05 m/s^2: 2 mm in the first 0.3 s, 10 cm in
// 2 s). B's origin lies 15 cm below the slab's top corner and above its lowest point.
inline Scene TiltedSlabWithPost() {
  const Eigen::Quaterniond R_WS(Eigen::AngleAxisd(10.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d p_WSo(0, 0, 0.5);
  Object slab = MakeBox("slab", 1.0, 0.4, 0.05, 0, 0, 0, 0, 0.171);
  slab.is_static = true;
  Object post = MakeBox("P", 0.04, 0.4, 0.3, 0, 0, 0, 0, 0.171);
  post.is_static = true;
  Scene s;
  s.name = "tilted_slab";
  s.objects = {
      OnSlab(slab, R_WS, p_WSo, {0, 0, -0.025}),
      OnSlab(MakeBox("B", 0.1, 0.1, 0.05, 0, 0, 0, 0.5, 0.171), R_WS, p_WSo, {0.35, 0, 0.025}),
      OnSlab(post, R_WS, p_WSo, {0.4201, 0, 0.15})};
  return s;
}

// Board across two boxes.
inline Scene Bridge() {
  Scene s;
  s.name = "bridge";
  s.objects = {MakeTable(), MakeBox("S1", 0.1, 0.1, 0.1, -0.15, 0, 0.05, 0.8),
               MakeBox("S2", 0.1, 0.1, 0.1, 0.15, 0, 0.05, 0.8),
               MakeBox("board", 0.4, 0.1, 0.02, 0, 0, 0.11, 0.3)};
  return s;
}

// Board on a support box, centre of mass 5 cm past the support's edge; a heavy counterweight
// on the board's inner end holds it. With `shifted_mass` the board's centre of mass is moved
// over the support so the counterweight is not needed (the paper's VL case).
inline Scene Counterweight(bool shifted_mass) {
  Scene s;
  s.name = shifted_mass ? "counterweight_shifted" : "counterweight";
  Object board = MakeBox("board", 0.36, 0.1, 0.02, 0.10, 0, 0.11, 0.3);
  if (shifted_mass) board.p_BoBcm_B = Eigen::Vector3d(-0.12, 0, 0);
  s.objects = {MakeTable(), MakeBox("support", 0.1, 0.1, 0.1, 0, 0, 0.05, 1.0), board,
               MakeBox("weight", 0.06, 0.06, 0.06, -0.04, 0, 0.15, 1.0)};
  return s;
}

// A board leaning on the top edge of a box at 30 degrees, its foot on the table.
inline Scene LeaningBoard() {
  const double theta = 30.0 * M_PI / 180.0;
  const double L = 0.4, t = 0.02, h = 0.16;
  const Eigen::Vector3d u(std::cos(theta), 0, std::sin(theta));   // along the board
  const Eigen::Vector3d n(-std::sin(theta), 0, std::cos(theta));  // board's upper normal
  // Lower foot corner at the origin; the centre is half a length along u, half t along n.
  const Eigen::Vector3d c = 0.5 * L * u + 0.5 * t * n;
  const double xe = h / std::tan(theta);  // where the board's underside is at height h
  Object board = MakeBox("board", L, 0.1, t, c.x(), 0, c.z() + 0.0005, 0.2, 0.9);
  board.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()));
  Scene s;
  s.name = "leaning";
  Object table = MakeTable();
  table.friction = 0.9;
  s.objects = {table, MakeBox("box", 0.1, 0.2, h, xe + 0.05, 0, 0.5 * h, 1.5, 0.9), board};
  return s;
}

// Two boxes side by side, touching along a vertical face.
inline Scene SideBySide() {
  Scene s;
  s.name = "side_by_side";
  s.objects = {MakeTable(), MakeBox("L", 0.1, 0.1, 0.15, -0.05, 0, 0.075, 0.5),
               MakeBox("R", 0.1, 0.1, 0.1, 0.05, 0, 0.05, 0.5)};
  return s;
}

// An upright cylinder carrying a box.
inline Scene CylinderPedestal() {
  Scene s;
  s.name = "pedestal";
  Object cyl;
  cyl.id = "cyl";
  cyl.shape = Cylinder{0.04, 0.15};
  cyl.position_WB = Eigen::Vector3d(0, 0, 0.075);
  cyl.mass_kg = 0.4;
  cyl.friction = 0.6;
  s.objects = {MakeTable(), cyl, MakeBox("top", 0.12, 0.12, 0.04, 0, 0, 0.17, 0.3)};
  return s;
}

// A sphere resting on the inner edges of two bars (a cradle).
inline Scene SphereCradle() {
  Scene s;
  s.name = "cradle";
  const double r = 0.05, gap = 0.06, h = 0.05;
  Object ball;
  ball.id = "ball";
  ball.shape = Sphere{r};
  ball.mass_kg = 0.3;
  ball.position_WB = Eigen::Vector3d(0, 0, h + std::sqrt(r * r - 0.25 * gap * gap));
  s.objects = {MakeTable(), MakeBox("barL", 0.06, 0.2, h, -0.5 * gap - 0.03, 0, 0.5 * h, 0.5),
               MakeBox("barR", 0.06, 0.2, h, 0.5 * gap + 0.03, 0, 0.5 * h, 0.5), ball};
  return s;
}

// A knock-on fall: a tall board B stands on its edge leaning 4 degrees against a heavy post
// A; a thin box C stands beyond the post. Removing A lets B topple, slowly at first, and
// B's top knocks C over some 0.4-0.5 s later: C is in R(A) though it never touches A, and
// it starts to move only after every other object has long been decided or quiet.
inline Scene KnockOn() {
  const double theta = 4.0 * M_PI / 180.0, c = std::cos(theta), s = std::sin(theta);
  // B: 0.02 x 0.1 x 0.4, turned by theta about y; its lower +x edge (the pivot) on the table.
  Object board =
      MakeBox("B", 0.02, 0.1, 0.4, 0.2 * s - 0.01 * c, 0, 0.0005 + 0.01 * s + 0.2 * c, 0.3, 0.7);
  board.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  // A's left face just touches B's upper +x corner, at x = 0.4 sin(theta).
  const double face_x = 0.4 * s + 0.0005;
  Scene scene;
  scene.name = "knock_on";
  scene.objects = {MakeTable(), MakeBox("A", 0.06, 0.15, 0.45, face_x + 0.03, 0, 0.225, 2.0, 0.7),
                   board, MakeBox("C", 0.03, 0.1, 0.2, 0.30, 0, 0.1005, 0.1, 0.7)};
  return scene;
}

// A graph's edges as (from id, to id) pairs, for comparing graphs by name.
using EdgeSet = std::set<std::pair<std::string, std::string>>;
inline EdgeSet Names(const SupportGraph& g) {
  EdgeSet out;
  for (const Edge& e : g.Edges()) out.insert({g.nodes()[e.from], g.nodes()[e.to]});
  return out;
}

}  // namespace supportbench::testing
