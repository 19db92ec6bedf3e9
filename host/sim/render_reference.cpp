#include "host/sim/render_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "host/sim/sim_hash.h"

namespace slamm::reference {
namespace {

using Eigen::Vector3d;

struct Hit {
  double s = std::numeric_limits<double>::infinity();  // distance along the unit ray
  Vector3d normal = Vector3d::UnitZ();                 // local frame, outward
};

// Smallest root > 0 of |o + s u - c|^2 = r^2 where o is outside the sphere.
std::optional<double> sphere_entry(const Vector3d& o, const Vector3d& u, const Vector3d& c,
                                   double r) {
  const Vector3d oc = o - c;
  const double b = oc.dot(u), cc = oc.squaredNorm() - r * r;
  const double disc = b * b - cc;
  if (disc < 0) return std::nullopt;
  const double s = -b - std::sqrt(disc);
  if (s <= 0) return std::nullopt;
  return s;
}

// Entry into the side of the cylinder x^2 + y^2 = r^2, |z| <= h.
std::optional<double> tube_entry(const Vector3d& o, const Vector3d& u, double r, double h) {
  const double a = u.x() * u.x() + u.y() * u.y();
  if (a < 1e-18) return std::nullopt;
  const double b = o.x() * u.x() + o.y() * u.y(), c = o.x() * o.x() + o.y() * o.y() - r * r;
  const double disc = b * b - a * c;
  if (disc < 0) return std::nullopt;
  const double s = (-b - std::sqrt(disc)) / a;
  if (s <= 0 || std::abs(o.z() + s * u.z()) > h) return std::nullopt;
  return s;
}

bool contains(const RenderShape& shape, const Vector3d& o) {
  switch (shape.kind) {
    case RenderShapeKind::box:
      return (o.cwiseAbs().array() < shape.half_extents.array()).all();
    case RenderShapeKind::cylinder:
      return o.head<2>().squaredNorm() < shape.radius * shape.radius &&
             std::abs(o.z()) < shape.half_length;
    case RenderShapeKind::sphere:
      return o.squaredNorm() < shape.radius * shape.radius;
    case RenderShapeKind::capsule: {
      const Vector3d axis_point(0, 0, std::clamp(o.z(), -shape.half_length, shape.half_length));
      return (o - axis_point).squaredNorm() < shape.radius * shape.radius;
    }
    case RenderShapeKind::plane:
      return o.z() < 0;
  }
  return false;
}

void consider(Hit& best, std::optional<double> s, const Vector3d& normal) {
  if (s && *s < best.s) best = {*s, normal};
}

std::optional<Hit> intersect(const RenderShape& shape, const Vector3d& o, const Vector3d& u) {
  if (contains(shape, o)) return std::nullopt;
  Hit best;
  const double r = shape.radius, h = shape.half_length;
  switch (shape.kind) {
    case RenderShapeKind::box: {
      // Each face: the plane hit, kept when it lies within the face.
      for (int axis = 0; axis < 3; ++axis) {
        if (u[axis] == 0) continue;
        const double side = u[axis] > 0 ? -1 : 1;  // the face the ray can enter through
        const double s = (side * shape.half_extents[axis] - o[axis]) / u[axis];
        if (s <= 0) continue;
        const Vector3d p = o + s * u;
        bool inside = true;
        for (int other = 0; other < 3; ++other) {
          if (other != axis && std::abs(p[other]) > shape.half_extents[other]) inside = false;
        }
        if (inside) consider(best, s, side * Vector3d::Unit(axis));
      }
      break;
    }
    case RenderShapeKind::sphere: {
      const auto s = sphere_entry(o, u, Vector3d::Zero(), r);
      if (s) consider(best, s, (o + *s * u) / r);
      break;
    }
    case RenderShapeKind::plane:
      if (u.z() < 0) consider(best, -o.z() / u.z(), Vector3d::UnitZ());
      break;
    case RenderShapeKind::cylinder:
    case RenderShapeKind::capsule: {
      if (const auto s = tube_entry(o, u, r, h)) {
        const Vector3d p = o + *s * u;
        consider(best, s, Vector3d(p.x(), p.y(), 0) / r);
      }
      for (const double z : {h, -h}) {
        if (shape.kind == RenderShapeKind::cylinder) {
          if (u.z() == 0) continue;
          const double s = (z - o.z()) / u.z();
          const Vector3d p = o + s * u;
          if (s > 0 && p.head<2>().squaredNorm() <= r * r)
            consider(best, s, Vector3d(0, 0, z > 0 ? 1 : -1));
        } else if (const auto s = sphere_entry(o, u, Vector3d(0, 0, z), r)) {
          consider(best, s, (o + *s * u - Vector3d(0, 0, z)) / r);
        }
      }
      break;
    }
  }
  if (!std::isfinite(best.s)) return std::nullopt;
  return best;
}

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
Vector3d linear(const sim::Rgb& c) {
  return {srgb_to_linear(c.x()), srgb_to_linear(c.y()), srgb_to_linear(c.z())};
}

double lattice(int x, int y, int z, std::uint32_t seed) {
  const std::uint32_t h = (static_cast<std::uint32_t>(x) * 73856093u) ^
                          (static_cast<std::uint32_t>(y) * 19349663u) ^
                          (static_cast<std::uint32_t>(z) * 83492791u) ^ seed;
  return sim_hash::unit(sim_hash::hash(h));
}

double value_noise(const Vector3d& p, std::uint32_t seed) {
  const Vector3d f = p.array().floor();
  const Vector3d t = p - f;
  const Vector3d w = (t.array() * t.array() * (3.0 - 2.0 * t.array())).matrix();
  const int x = static_cast<int>(f.x()), y = static_cast<int>(f.y()), z = static_cast<int>(f.z());
  double sum = 0;
  for (int k = 0; k < 8; ++k) {
    const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
    sum += (dx ? w.x() : 1 - w.x()) * (dy ? w.y() : 1 - w.y()) * (dz ? w.z() : 1 - w.z()) *
           lattice(x + dx, y + dy, z + dz, seed);
  }
  return sum;
}

Vector3d albedo(const sim::Appearance& a, const Vector3d& p, std::uint32_t seed) {
  if (!a.texture) return linear(a.color);
  const sim::ProceduralTexture& t = *a.texture;
  const double angle = t.angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(angle), s = std::sin(angle);
  const Vector3d q(c * p.x() + s * p.y(), -s * p.x() + c * p.y(), p.z());
  double blend = 0;
  switch (t.kind) {
    case sim::ProceduralTexture::Kind::kChecker: {
      const Vector3d cell = (q / t.scale).array().floor();
      blend = static_cast<double>((static_cast<long>(cell.x() + cell.y() + cell.z()) % 2 + 2) % 2);
      break;
    }
    case sim::ProceduralTexture::Kind::kStripes: {
      const double x = q.x() / t.scale;
      blend = x - std::floor(x) < 0.5 ? 0 : 1;
      break;
    }
    case sim::ProceduralTexture::Kind::kNoise:
      blend = 0.65 * value_noise(p / t.scale, seed) +
              0.35 * value_noise(2 * p / t.scale, seed ^ 0x9e3779b9u);
      break;
  }
  return (1 - blend) * linear(t.colors[0]) + blend * linear(t.colors[1]);
}

}  // namespace

SimPixel render_pixel(const RenderWorld& world, const Intrinsics& k,
                      const sim::Pose& T_world_camera, double x, double y) {
  const Vector3d ray_c((x - double{k.cx}) / double{k.fx}, (y - double{k.cy}) / double{k.fy}, 1.0);
  const Vector3d origin = T_world_camera.translation();
  const Vector3d dir = T_world_camera.linear() * ray_c;
  const Vector3d u = dir.normalized();

  const RenderShape* nearest = nullptr;
  Hit best;
  for (const RenderShape& shape : world.shapes) {
    const sim::Pose local = shape.T_world_shape.inverse();
    const auto hit = intersect(shape, local * origin, local.linear() * u);
    if (hit && hit->s < best.s) {
      best = *hit;
      nearest = &shape;
    }
  }
  SimPixel out;
  if (nearest == nullptr) return out;
  const Vector3d point = origin + best.s * u;
  out.hit = true;
  out.depth = best.s / dir.norm();
  out.id = nearest->id;
  out.normal = (nearest->T_world_shape.linear() * best.normal).normalized();
  out.cos_view = std::abs(out.normal.dot(u));

  const std::uint32_t seed = sim_hash::texture_seed(world.seed);
  Vector3d colour = albedo(nearest->appearance, nearest->T_world_shape.inverse() * point, seed);
  if (nearest->decal_target && best.normal.z() > 0.5) {
    for (const RenderDecal& d : world.decals) {
      const Vector3d q = d.T_world_decal.inverse() * point;
      if (std::abs(q.x()) <= d.half_size.x() && std::abs(q.y()) <= d.half_size.y()) {
        colour = albedo(d.appearance, q, seed);
        out.id = d.id;
      }
    }
  }
  Vector3d light = Vector3d::Zero();
  for (const sim::Light& l : world.lights) {
    const Vector3d c = l.color.cast<double>();
    switch (l.kind) {
      case sim::Light::Kind::kAmbient:
        light += c;
        break;
      case sim::Light::Kind::kDirectional:
        light += c * std::max(0.0, out.normal.dot(-l.direction.normalized()));
        break;
      case sim::Light::Kind::kPoint:
        light += c * std::max(0.0, out.normal.dot((l.position - point).normalized()));
        break;
    }
  }
  const Vector3d shaded = colour.cwiseProduct(light);
  out.srgb =
      Vector3d(linear_to_srgb(shaded.x()), linear_to_srgb(shaded.y()), linear_to_srgb(shaded.z()));
  return out;
}

}  // namespace slamm::reference
