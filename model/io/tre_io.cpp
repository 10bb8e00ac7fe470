// TubeTK / ITK SpatialObject text files (.tre): a Scene of objects, each "Key = Value" lines;
// Tube objects end with "Points =" and NPoints rows of PointDim numbers.
// A tube point in world mm = the chain of object transforms (TransformMatrix, Offset), from the
// tube up through its ParentIDs, applied to ElementSpacing (.) (x, y, z); its radius is
// r * ElementSpacing[0] (ITK's convention).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <sstream>

#include "../input_error.h"
#include "file_access.h"
#include "text_parsing.h"
#include "tree_io.h"

namespace tc {

namespace {

struct TreObject {
  std::string type;
  int line = 0;
  std::map<std::string, std::string> fields;
  std::vector<double> values;  // NPoints x PointDim, for tubes
  std::vector<std::string> pointDim;
};

class Cursor {
 public:
  explicit Cursor(const std::string& text) : text_(text) {}
  bool atEnd() const { return pos_ >= text_.size(); }
  int line() const { return line_; }
  std::string_view nextLine() {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    const std::string_view l(text_.data() + pos_, end - pos_);
    pos_ = std::min(end + 1, text_.size());  // never past the end: nextWord() slices from pos_
    ++line_;
    return l;
  }
  // Next whitespace-separated word, crossing lines; empty at the end.
  std::string_view nextWord() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return std::string_view(text_).substr(start, pos_ - start);
  }

 private:
  const std::string& text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

bool isTubeType(const std::string& t) { return t == "Tube" || t == "VesselTube" || t == "DTITube"; }

std::vector<double> numberList(const TreObject& o, const std::string& key, std::size_t n, const std::string& where,
                               std::vector<double> fallback) {
  const auto it = o.fields.find(key);
  if (it == o.fields.end()) return fallback;
  const auto w = splitWords(it->second);
  if (w.size() < n) throw InputError(where + ": " + key + ": " + std::to_string(w.size()) + " values, expected " + std::to_string(n));
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(parseDouble(w[i], where + ": " + key));
    if (!std::isfinite(out.back())) throw InputError(where + ": " + key + ": not finite");
  }
  return out;
}

struct ObjectTransform {
  glm::dmat3 matrix{1.0};
  glm::dvec3 offset{0.0};
  glm::dvec3 spacing{1.0};
  int parentId = -1;
};

}  // namespace

VesselTree parseTre(const std::string& bytes, const std::string& name) {
  Cursor cur(bytes);
  std::vector<TreObject> objects;
  while (!cur.atEnd()) {
    const std::string_view raw = trim(cur.nextLine());
    if (raw.empty()) continue;
    const auto eq = raw.find('=');
    if (eq == std::string_view::npos)
      throw InputError(name + ": line " + std::to_string(cur.line()) + ": expected 'Key = Value', got '" +
                       std::string(raw.substr(0, 40)) + "'");
    const std::string key(trim(raw.substr(0, eq)));
    const std::string value(trim(raw.substr(eq + 1)));
    if (key == "ObjectType") {
      objects.push_back({value, cur.line(), {}, {}, {}});
      continue;
    }
    if (objects.empty()) throw InputError(name + ": line " + std::to_string(cur.line()) + ": " + key + " before any ObjectType (not a .tre file?)");
    TreObject& o = objects.back();
    o.fields[key] = value;
    if (key == "Points" && isTubeType(o.type)) {
      const std::string where = name + ": tube at line " + std::to_string(o.line);
      if (o.fields.count("BinaryPoints") && lowercase(o.fields["BinaryPoints"]) == "true")
        throw InputError(where + ": BinaryPoints = True is not supported (write the tubes as ASCII)");
      const auto np = o.fields.find("NPoints");
      if (np == o.fields.end()) throw InputError(where + ": Points before NPoints");
      const std::int64_t n = parseInteger(trim(np->second), where + ": NPoints");
      if (n < 0) throw InputError(where + ": NPoints: " + std::to_string(n) + ", expected >= 0");
      if (const auto pd = o.fields.find("PointDim"); pd != o.fields.end()) {
        for (auto w : splitWords(pd->second)) o.pointDim.emplace_back(w);
      } else {
        o.pointDim = {"x", "y", "z", "r"};
      }
      const std::size_t dim = o.pointDim.size();
      // Each number takes at least two bytes of text, which bounds the claim by the file size.
      if (static_cast<std::uint64_t>(n) * dim > bytes.size() / 2 + 1)
        throw InputError(where + ": NPoints: " + std::to_string(n) + " points of " + std::to_string(dim) +
                         " values cannot fit in the " + std::to_string(bytes.size()) + "-byte file");
      o.values.reserve(static_cast<std::size_t>(n) * dim);
      for (std::int64_t i = 0; i < n; ++i)
        for (std::size_t d = 0; d < dim; ++d) {
          const std::string_view w = cur.nextWord();
          if (w.empty())
            throw InputError(where + ": truncated: point " + std::to_string(i) + " of " + std::to_string(n) + " is missing");
          o.values.push_back(parseDouble(w, where + ": point " + std::to_string(i) + ": " + o.pointDim[d]));
        }
    }
  }
  if (objects.empty()) throw InputError(name + ": no objects (not a .tre file?)");

  std::map<int, ObjectTransform> transforms;
  for (const TreObject& o : objects) {
    const auto idIt = o.fields.find("ID");
    if (idIt == o.fields.end()) continue;
    const std::string where = name + ": " + o.type + " at line " + std::to_string(o.line);
    ObjectTransform t;
    const auto m = numberList(o, "TransformMatrix", 9, where, {1, 0, 0, 0, 1, 0, 0, 0, 1});
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) t.matrix[c][r] = m[static_cast<std::size_t>(c * 3 + r)];
    const auto off = numberList(o, "Offset", 3, where, {0, 0, 0});
    const auto sp = numberList(o, "ElementSpacing", 3, where, {1, 1, 1});
    t.offset = {off[0], off[1], off[2]};
    t.spacing = {sp[0], sp[1], sp[2]};
    if (const auto p = o.fields.find("ParentID"); p != o.fields.end()) t.parentId = static_cast<int>(parseInteger(trim(p->second), where + ": ParentID"));
    transforms[static_cast<int>(parseInteger(trim(idIt->second), where + ": ID"))] = t;
  }
  const auto toWorld = [&](int id, glm::dvec3 p, const std::string& where) {
    // Object transforms up the parent chain; a cycle is caught by the depth bound.
    int guard = 0;
    for (int cur = id; cur >= 0;) {
      const auto it = transforms.find(cur);
      if (it == transforms.end() || it->second.parentId == cur) break;  // a self-parent is reported below
      p = it->second.matrix * p + it->second.offset;
      cur = it->second.parentId;
      if (cur == id || ++guard > static_cast<int>(transforms.size()))
        throw InputError(where + ": ParentID chain forms a cycle");
    }
    return p;
  };

  VesselTreeBuilder builder;
  for (const TreObject& o : objects) {
    if (!isTubeType(o.type)) continue;
    const std::string where = name + ": tube at line " + std::to_string(o.line);
    if (!o.fields.count("ID")) throw InputError(where + ": missing field ID");
    const int id = static_cast<int>(parseInteger(trim(o.fields.at("ID")), where + ": ID"));
    int parentId = -1;
    if (const auto p = o.fields.find("ParentID"); p != o.fields.end()) parentId = static_cast<int>(parseInteger(trim(p->second), where + ": ParentID"));
    int parentPoint = -1;
    if (const auto p = o.fields.find("ParentPoint"); p != o.fields.end())
      parentPoint = static_cast<int>(parseInteger(trim(p->second), where + ": ParentPoint"));
    // A ParentID naming a Group or the Scene is a transform parent, not a vessel parent.
    const auto parentObj = std::find_if(objects.begin(), objects.end(), [&](const TreObject& q) {
      return q.fields.count("ID") && q.fields.at("ID") == std::to_string(parentId);
    });
    if (parentId >= 0 && parentObj != objects.end() && !isTubeType(parentObj->type)) {
      parentId = Vessel::kNoParent;
      parentPoint = -1;
    }
    if (parentId < 0) parentId = Vessel::kNoParent;
    const auto col = [&](const char* f) {
      for (std::size_t i = 0; i < o.pointDim.size(); ++i)
        if (o.pointDim[i] == f) return static_cast<int>(i);
      return -1;
    };
    const int cx = col("x"), cy = col("y"), cz = col("z");
    int cr = col("r");
    if (cr < 0) cr = col("R");
    if (cr < 0) cr = col("radius");
    if (cx < 0 || cy < 0 || cz < 0 || cr < 0) throw InputError(where + ": PointDim lacks one of x, y, z, r");
    const auto dim = o.pointDim.size();
    const ObjectTransform& t = transforms[id];
    std::vector<TubePoint> pts;
    for (std::size_t i = 0; dim > 0 && i < o.values.size() / dim; ++i) {
      const double* v = &o.values[i * dim];
      const glm::dvec3 local = t.spacing * glm::dvec3(v[cx], v[cy], v[cz]);
      pts.push_back({toWorld(id, local, where), v[cr] * t.spacing.x});
      if (!std::isfinite(pts.back().radiusMm) || pts.back().radiusMm <= 0)
        throw InputError(where + ": tube " + std::to_string(id) + ": point " + std::to_string(i) + ": radius " +
                         std::to_string(v[cr]) + ", expected a finite number > 0");
    }
    builder.addVessel(id, parentId, parentPoint, pts);
  }
  if (builder.vesselCount() == 0) throw InputError(name + ": no Tube objects");
  try {
    return std::move(builder).build();
  } catch (const InputError& e) {
    throw withContext(name, e);
  }
}

VesselTree readTre(const std::string& path, const LoadLimits& limits) {
  return parseTre(readWholeFile(path, limits), path);
}

void writeTre(const std::string& path, const VesselTree& tree) {
  const auto num = [](double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", d);
    return std::string(buf);
  };
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "ObjectType = Scene\nNDims = 3\nNObjects = " << tree.vesselCount() << "\n";
    for (std::size_t i = 0; i < tree.vesselCount(); ++i) {
      const Vessel& v = tree.vessels()[i];
      out << "ObjectType = Tube\nNDims = 3\nID = " << v.id << "\nParentID = " << v.parentId << "\n";
      if (v.parentId != Vessel::kNoParent && v.parentPoint >= 0) out << "ParentPoint = " << v.parentPoint << "\n";
      out << "Root = " << (v.parentId == Vessel::kNoParent ? "True" : "False") << "\nArtery = True\n";
      out << "TransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = 0 0 0\nCenterOfRotation = 0 0 0\nElementSpacing = 1 1 1\n";
      out << "PointDim = x y z r\nNPoints = " << v.pointCount << "\nPoints =\n";
      for (const TubePoint& p : tree.pointsOf(static_cast<int>(i)))
        out << num(p.positionMm.x) << " " << num(p.positionMm.y) << " " << num(p.positionMm.z) << " " << num(p.radiusMm) << "\n";
    }
  });
}

}  // namespace tc
