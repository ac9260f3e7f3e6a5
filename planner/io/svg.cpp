#include "planner/io/svg.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <tuple>

namespace lf::planner {
namespace {

constexpr double kMarginPx = 24;
constexpr double kMinMarkPx = 3;  // goal crosses stay visible for tiny r_t

// Workspace metres to SVG pixels; SVG's y grows downwards, so y is flipped.
class TopDownView {
 public:
  TopDownView(const Workspace& workspace, double width_px)
      : min_(workspace.min.head<2>()), max_(workspace.max.head<2>()) {
    const double extent = std::max(max_.x() - min_.x(), 1e-9);
    scale_ = std::max(width_px - 2 * kMarginPx, 1.0) / extent;
  }
  double x(double metres) const { return kMarginPx + (metres - min_.x()) * scale_; }
  double y(double metres) const { return kMarginPx + (max_.y() - metres) * scale_; }
  double length(double metres) const { return metres * scale_; }
  double width_px() const { return 2 * kMarginPx + length(max_.x() - min_.x()); }
  double height_px() const { return 2 * kMarginPx + length(max_.y() - min_.y()); }

 private:
  Vec2 min_;
  Vec2 max_;
  double scale_ = 1;
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

// Well-separated hues (golden angle), fixed saturation and value: readable on white.
std::string agent_colour(std::size_t index) {
  const double hue = std::fmod(static_cast<double>(index) * 137.508, 360.0) / 60.0;
  const double value = 0.78, saturation = 0.8;
  const double chroma = value * saturation;
  const double second = chroma * (1 - std::fabs(std::fmod(hue, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue) % 6) {
    case 0:
      r = chroma, g = second;
      break;
    case 1:
      r = second, g = chroma;
      break;
    case 2:
      g = chroma, b = second;
      break;
    case 3:
      g = second, b = chroma;
      break;
    case 4:
      r = second, b = chroma;
      break;
    default:
      r = chroma, b = second;
      break;
  }
  const double offset = value - chroma;
  const auto channel = [offset](double c) {
    return static_cast<int>(std::lround((c + offset) * 255));
  };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", channel(r), channel(g), channel(b));
  return text;
}

void rect(std::ostringstream& svg, const TopDownView& view, const Vec2& min, const Vec2& max,
          const std::string& style) {
  svg << "<rect x=\"" << number(view.x(min.x())) << "\" y=\"" << number(view.y(max.y()))
      << "\" width=\"" << number(view.length(max.x() - min.x())) << "\" height=\""
      << number(view.length(max.y() - min.y())) << "\"" << (style.empty() ? "" : " " + style)
      << "/>\n";
}

void circle(std::ostringstream& svg, const TopDownView& view, const Vec2& center, double radius,
            const std::string& style) {
  svg << "<circle cx=\"" << number(view.x(center.x())) << "\" cy=\"" << number(view.y(center.y()))
      << "\" r=\"" << number(view.length(radius)) << "\" " << style << "/>\n";
}

void draw_obstacle(std::ostringstream& svg, const TopDownView& view, const Obstacle& obstacle) {
  const std::string style = "class=\"obstacle\"";
  if (const auto* sphere = std::get_if<SphereObstacle>(&obstacle)) {
    circle(svg, view, sphere->center.head<2>(), sphere->radius, style);
  } else if (const auto* cylinder = std::get_if<CylinderObstacle>(&obstacle)) {
    circle(svg, view, cylinder->center, cylinder->radius, style);
  } else if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
    rect(svg, view, box->min.head<2>(), box->max.head<2>(), style);
  }
}

// Occupied leaves that an agent could touch (z within the workspace, widened by r), projected
// top-down; leaves stacked above one another are drawn once.
void draw_octomap(std::ostringstream& svg, const TopDownView& view, const Instance& instance) {
  const octomap::OcTree& tree = *instance.octomap;
  const Workspace& workspace = instance.workspace;
  const double reach = instance.max_radius();
  std::set<std::tuple<long, long, long>> drawn;
  svg << "<g class=\"octomap\">\n";
  for (auto leaf = tree.begin_leafs(), end = tree.end_leafs(); leaf != end; ++leaf) {
    if (!tree.isNodeOccupied(*leaf)) continue;
    const double half = leaf.getSize() / 2;
    const Vec3 center(leaf.getX(), leaf.getY(), leaf.getZ());
    if (center.z() + half < workspace.min.z() - reach) continue;
    if (center.z() - half > workspace.max.z() + reach) continue;
    const auto key = std::make_tuple(std::lround(center.x() / half), std::lround(center.y() / half),
                                     std::lround(half / tree.getResolution() * 2));
    if (!drawn.insert(key).second) continue;
    const Vec2 corner = center.head<2>() - Vec2::Constant(half);
    rect(svg, view, corner, corner + Vec2::Constant(2 * half), "");
  }
  svg << "</g>\n";
}

void draw_path(std::ostringstream& svg, const TopDownView& view, const Path& path,
               const std::string& colour) {
  svg << "<polyline class=\"path\" stroke=\"" << colour << "\" points=\"";
  for (const Vec3& point : path)
    svg << number(view.x(point.x())) << ',' << number(view.y(point.y())) << ' ';
  svg << "\"/>\n";
}

void draw_goal(std::ostringstream& svg, const TopDownView& view, const Instance& instance,
               const AgentTask& agent, const std::string& colour) {
  const double arm = std::max(view.length(instance.target_radius), kMinMarkPx);
  const double x = view.x(agent.goal.x()), y = view.y(agent.goal.y());
  svg << "<g class=\"goal\" stroke=\"" << colour << "\">";
  svg << "<line x1=\"" << number(x - arm) << "\" y1=\"" << number(y - arm) << "\" x2=\""
      << number(x + arm) << "\" y2=\"" << number(y + arm) << "\"/>";
  svg << "<line x1=\"" << number(x - arm) << "\" y1=\"" << number(y + arm) << "\" x2=\""
      << number(x + arm) << "\" y2=\"" << number(y - arm) << "\"/>";
  svg << "<circle cx=\"" << number(x) << "\" cy=\"" << number(y) << "\" r=\""
      << number(view.length(instance.target_radius)) << "\"/></g>\n";
}

// A multirotor is drawn as its circle, a ground robot as the square around its disc, each at its
// own radius, so a mixed fleet's kinds and sizes read at a glance.
void draw_body(std::ostringstream& svg, const TopDownView& view, const Instance& instance,
               std::size_t index, const std::string& colour) {
  const Vec2 center = instance.agents[index].start.head<2>();
  const double radius = instance.radius_of(index);
  if (instance.kind_of(index) == RobotKind::ground) {
    rect(svg, view, center - Vec2::Constant(radius), center + Vec2::Constant(radius),
         "class=\"start ground\" stroke=\"" + colour + "\"");
  } else {
    circle(svg, view, center, radius, "class=\"start\" stroke=\"" + colour + "\"");
  }
}

void draw_agent(std::ostringstream& svg, const TopDownView& view, const Instance& instance,
                std::size_t index, const SvgOptions& options) {
  const AgentTask& agent = instance.agents[index];
  const std::string colour = agent_colour(index);
  draw_body(svg, view, instance, index, colour);
  draw_goal(svg, view, instance, agent, colour);
  if (!options.agent_ids) return;
  // Centred above the start, where neighbouring starts' labels do not collide.
  const double above = view.length(instance.radius_of(index)) + 3;
  svg << "<text x=\"" << number(view.x(agent.start.x())) << "\" y=\""
      << number(view.y(agent.start.y()) - above) << "\" fill=\"" << colour << "\">"
      << escape_xml(agent.id) << "</text>\n";
}

// In a fleet of both kinds, one line in the bottom margin says which shape is which.
void draw_legend(std::ostringstream& svg, const TopDownView& view, const Instance& instance) {
  bool ground = false, multirotor = false;
  for (std::size_t i = 0; i < instance.agents.size(); ++i)
    (instance.kind_of(i) == RobotKind::ground ? ground : multirotor) = true;
  if (!ground || !multirotor) return;
  svg << "<text class=\"legend\" x=\"" << number(kMarginPx) << "\" y=\""
      << number(view.height_px() - kMarginPx / 3)
      << "\">circles: multirotors, squares: ground robots (at their radius)</text>\n";
}

constexpr const char* kStyle =
    "<style>"
    ".workspace{fill:#fff;stroke:#000;stroke-width:1.5}"
    ".obstacle{fill:#666}"
    ".octomap{fill:#bbb}"
    ".path{fill:none;stroke-width:1.5;stroke-linejoin:round;opacity:0.85}"
    ".start{fill:none;stroke-width:1.5}"
    ".goal{fill:none;stroke-width:1.2}"
    "text{font:10px sans-serif;text-anchor:middle}"
    ".legend{text-anchor:start}"
    "</style>\n";

}  // namespace

std::string escape_xml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string render_svg(const Instance& instance, const std::vector<Path>& paths,
                       const SvgOptions& options) {
  const TopDownView view(instance.workspace, options.width_px);
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(view.width_px())
      << "\" height=\"" << number(view.height_px()) << "\" viewBox=\"0 0 "
      << number(view.width_px()) << ' ' << number(view.height_px()) << "\">\n"
      << kStyle;
  rect(svg, view, instance.workspace.min.head<2>(), instance.workspace.max.head<2>(),
       "class=\"workspace\"");
  if (instance.octomap) draw_octomap(svg, view, instance);
  for (const Obstacle& obstacle : instance.obstacles) draw_obstacle(svg, view, obstacle);
  for (std::size_t i = 0; i < paths.size(); ++i) draw_path(svg, view, paths[i], agent_colour(i));
  for (std::size_t i = 0; i < instance.agents.size(); ++i)
    draw_agent(svg, view, instance, i, options);
  draw_legend(svg, view, instance);
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace lf::planner
