#include "scene/xml_tree.h"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "scene/xml_values.h"

namespace wf {
namespace {

constexpr ObjectTag kObjectTags[] = {ObjectTag::kScene,   ObjectTag::kMesh,       ObjectTag::kBsdf,
                                     ObjectTag::kEmitter, ObjectTag::kCamera,     ObjectTag::kIntegrator,
                                     ObjectTag::kSampler, ObjectTag::kRFilter,    ObjectTag::kTest,
                                     ObjectTag::kTexture};
constexpr PropertyType kPropertyTypes[] = {
    PropertyType::kBoolean, PropertyType::kInteger, PropertyType::kFloat,  PropertyType::kString,
    PropertyType::kPoint,   PropertyType::kVector,  PropertyType::kColor, PropertyType::kTransform};
constexpr const char* kTransformOps[] = {"translate", "scale", "rotate", "lookat", "matrix"};

std::optional<ObjectTag> AsObjectTag(const char* name) {
  for (ObjectTag t : kObjectTags)
    if (std::strcmp(name, ObjectTagName(t)) == 0) return t;
  return std::nullopt;
}

std::optional<PropertyType> AsPropertyType(const char* name) {
  for (PropertyType t : kPropertyTypes)
    if (std::strcmp(name, PropertyTypeName(t)) == 0) return t;
  return std::nullopt;
}

bool IsTransformOp(const char* name) {
  return std::any_of(std::begin(kTransformOps), std::end(kTransformOps),
                     [&](const char* op) { return std::strcmp(name, op) == 0; });
}

/// Which objects may be nested in which (Nori's addChild rules, plus point emitters in scenes).
bool MayContain(ObjectTag parent, ObjectTag child) {
  switch (parent) {
    case ObjectTag::kScene:
      return child == ObjectTag::kMesh || child == ObjectTag::kEmitter || child == ObjectTag::kCamera ||
             child == ObjectTag::kIntegrator || child == ObjectTag::kSampler;
    case ObjectTag::kMesh: return child == ObjectTag::kBsdf || child == ObjectTag::kEmitter;
    case ObjectTag::kCamera: return child == ObjectTag::kRFilter;
    case ObjectTag::kTest: return child == ObjectTag::kBsdf || child == ObjectTag::kScene;
    case ObjectTag::kBsdf: return child == ObjectTag::kTexture;  // scene/texture_desc.h
    default: return false;
  }
}

bool IsBlank(const char* s) {
  for (; *s; ++s)
    if (!std::strchr(" \t\r\n", *s)) return false;
  return true;
}

/// Walks one pugixml document. Keeps the untouched text to turn byte offsets into line:column.
class TreeParser {
 public:
  TreeParser(const std::string& xml, const std::string& fileName) : text_(xml), file_(fileName) {
    lineStarts_.push_back(0);
    for (size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') lineStarts_.push_back(i + 1);
  }

  XmlObject ParseRoot() {
    // Parsed in place in our own copy, so that attribute names point into a buffer whose
    // offsets equal those of the original text.
    buffer_ = text_;
    const pugi::xml_parse_result result =
        doc_.load_buffer_inplace(buffer_.data(), buffer_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!result) Fail(At(result.offset), std::string("malformed XML: ") + result.description());
    pugi::xml_node root;
    for (pugi::xml_node n : doc_.children()) {
      CheckNotText(n, "the document");
      if (n.type() != pugi::node_element) continue;
      if (root) Fail(At(n), fmt::format("more than one root element (<{}> and <{}>)", root.name(), n.name()));
      root = n;
    }
    if (!root) Fail(At(0), "the document has no root element");
    const std::optional<ObjectTag> tag = AsObjectTag(root.name());
    if (!tag || (*tag != ObjectTag::kScene && *tag != ObjectTag::kTest))
      Fail(At(root), fmt::format("the root element must be <scene> or <test>, found <{}>", root.name()));
    return ParseObject(root, *tag);
  }

 private:
  SourceLocation At(ptrdiff_t offset) const {
    offset = std::clamp<ptrdiff_t>(offset, 0, ptrdiff_t(text_.size()));
    const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), size_t(offset));
    const size_t line = size_t(it - lineStarts_.begin());  // 1-based: upper_bound is past the start
    return {file_, int(line), int(size_t(offset) - lineStarts_[line - 1]) + 1};
  }
  /// An element's location is its '<' (pugixml's offset is that of the name after it).
  SourceLocation At(pugi::xml_node n) const { return At(n.offset_debug() - 1); }
  SourceLocation At(pugi::xml_attribute a) const { return At(a.name() - buffer_.data()); }

  [[noreturn]] void Fail(const SourceLocation& where, const std::string& message) const {
    throw Error(where.ToString() + ": " + message);
  }

  void CheckNotText(pugi::xml_node n, const std::string& inside) const {
    if ((n.type() != pugi::node_pcdata && n.type() != pugi::node_cdata) || IsBlank(n.value())) return;
    // Point at the first word, and quote the text on one line.
    std::string_view text = n.value();
    const size_t lead = text.find_first_not_of(" \t\r\n");
    text = text.substr(lead, text.find_last_not_of(" \t\r\n") + 1 - lead);
    std::string oneLine(text.substr(0, 40));
    std::replace_if(oneLine.begin(), oneLine.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    Fail(At(n.offset_debug() + ptrdiff_t(lead)),
         fmt::format("unexpected text '{}{}' in {}", oneLine, text.size() > 40 ? "..." : "", inside));
  }

  /// Every attribute must be one of `names`, each exactly once (all of them are required).
  void CheckAttributes(pugi::xml_node n, std::initializer_list<const char*> names) const {
    const std::string tag = fmt::format("<{}>", n.name());
    for (pugi::xml_attribute a : n.attributes()) {
      if (std::none_of(names.begin(), names.end(), [&](const char* s) { return std::strcmp(s, a.name()) == 0; }))
        Fail(At(a), fmt::format("unexpected attribute '{}' in {}", a.name(), tag));
      for (pugi::xml_attribute b = a.next_attribute(); b; b = b.next_attribute())
        if (std::strcmp(a.name(), b.name()) == 0)
          Fail(At(b), fmt::format("attribute '{}' is given twice in {}", a.name(), tag));
    }
    for (const char* name : names)
      if (!n.attribute(name)) Fail(At(n), fmt::format("missing attribute '{}' in {}", name, tag));
  }

  void CheckNoChildren(pugi::xml_node n) const {
    const std::string tag = fmt::format("<{}>", n.name());
    for (pugi::xml_node c : n.children()) {
      CheckNotText(c, tag);
      if (c.type() == pugi::node_element) Fail(At(c), fmt::format("{} cannot contain <{}>", tag, c.name()));
    }
  }

  XmlObject ParseObject(pugi::xml_node n, ObjectTag tag);
  Property ParseProperty(pugi::xml_node n, PropertyType type);
  Transform ParseTransform(pugi::xml_node n);
  Transform ParseTransformOp(pugi::xml_node op);

  std::string text_;    // as given: line numbers are counted here
  std::string buffer_;  // pugixml's in-place copy
  std::string file_;
  std::vector<size_t> lineStarts_;
  pugi::xml_document doc_;
};

XmlObject TreeParser::ParseObject(pugi::xml_node n, ObjectTag tag) {
  XmlObject obj;
  obj.tag = tag;
  obj.where = At(n);
  if (tag == ObjectTag::kScene) {
    CheckAttributes(n, {});
    obj.props.SetOwner("scene", obj.where);
  } else if (tag == ObjectTag::kTexture) {  // <texture type="..." name="albedo">
    CheckAttributes(n, {"type", "name"});
    obj.type = n.attribute("type").value();
    obj.name = n.attribute("name").value();
    obj.props.SetOwner("texture '" + obj.type + "'", obj.where);
  } else {
    CheckAttributes(n, {"type"});
    obj.type = n.attribute("type").value();
    obj.props.SetOwner(std::string(ObjectTagName(tag)) + " '" + obj.type + "'", obj.where);
  }
  const std::string inside = fmt::format("<{}>", n.name());
  for (pugi::xml_node c : n.children()) {
    CheckNotText(c, inside);
    if (c.type() != pugi::node_element) continue;
    if (const std::optional<ObjectTag> childTag = AsObjectTag(c.name())) {
      if (!MayContain(tag, *childTag))
        Fail(At(c), fmt::format("<{}> cannot appear inside {}", c.name(), inside));
      obj.children.push_back(ParseObject(c, *childTag));
    } else if (const std::optional<PropertyType> type = AsPropertyType(c.name())) {
      obj.props.Add(c.attribute("name").value(), ParseProperty(c, *type));
    } else if (IsTransformOp(c.name())) {
      Fail(At(c), fmt::format("<{}> must be inside a <transform>", c.name()));
    } else {
      Fail(At(c), fmt::format("unknown tag <{}>", c.name()));
    }
  }
  return obj;
}

Property TreeParser::ParseProperty(pugi::xml_node n, PropertyType type) {
  Property p;
  p.type = type;
  p.where = At(n);
  if (type == PropertyType::kTransform) {
    CheckAttributes(n, {"name"});
    p.transform = ParseTransform(n);
  } else {
    CheckAttributes(n, {"name", "value"});
    CheckNoChildren(n);
    const pugi::xml_attribute value = n.attribute("value");
    const SourceLocation at = At(value);
    p.valueWhere = at;
    switch (type) {
      case PropertyType::kBoolean: p.boolean = ParseBoolean(value.value(), at); break;
      case PropertyType::kInteger: p.integer = ParseInteger(value.value(), at); break;
      case PropertyType::kFloat: p.real = ParseFloat(value.value(), at); break;
      case PropertyType::kString: p.string = value.value(); break;
      case PropertyType::kColor: p.vec = ParseVec3(value.value(), at); break;
      default:  // point, vector: 3 numbers, or 2 where a getter asks for a 2D value
        p.vec = ParseVec2Or3(value.value(), at, &p.components);
        p.string = value.value();
        break;
    }
  }
  if (*n.attribute("name").value() == '\0') Fail(At(n.attribute("name")), "empty property name");
  return p;
}

Transform TreeParser::ParseTransform(pugi::xml_node n) {
  Transform t;
  for (pugi::xml_node c : n.children()) {
    CheckNotText(c, "<transform>");
    if (c.type() != pugi::node_element) continue;
    if (!IsTransformOp(c.name()))
      Fail(At(c), fmt::format("<{}> cannot appear inside <transform> (expected translate, scale, rotate, "
                              "lookat or matrix)", c.name()));
    // Document order: each op applies after the ones before it.
    t = ParseTransformOp(c) * t;
  }
  if (!t.IsInvertible()) Fail(At(n), "the transform is singular (not invertible)");
  return t;
}

Transform TreeParser::ParseTransformOp(pugi::xml_node op) {
  const std::string name = op.name();
  CheckNoChildren(op);
  auto vec = [&](const char* attr) { return ParseVec3(op.attribute(attr).value(), At(op.attribute(attr))); };
  if (name == "translate" || name == "scale") {
    CheckAttributes(op, {"value"});
    return name == "translate" ? Transform::Translate(vec("value")) : Transform::Scale(vec("value"));
  }
  if (name == "rotate") {
    CheckAttributes(op, {"angle", "axis"});
    const float angle = ParseFloat(op.attribute("angle").value(), At(op.attribute("angle")));
    const Vec3 axis = vec("axis");
    if (Dot(axis, axis) == 0) Fail(At(op.attribute("axis")), "the rotation axis is zero");
    return Transform::Rotate(angle, axis);
  }
  if (name == "lookat") {
    CheckAttributes(op, {"origin", "target", "up"});
    const Vec3 origin = vec("origin"), target = vec("target"), up = vec("up");
    const Vec3 dir = target - origin;
    // Degenerate when there is no view direction or `up` does not fix a roll around it.
    if (Dot(dir, dir) == 0 || Dot(Cross(up, dir), Cross(up, dir)) == 0)
      Fail(At(op), "degenerate lookat: origin equals target, or up is parallel to the view direction");
    return Transform::LookAt(origin, target, up);
  }
  CheckAttributes(op, {"value"});  // matrix: 16 numbers, row by row
  const std::vector<double> v = ParseDoubles(op.attribute("value").value(), 16, At(op.attribute("value")));
  Transform::Matrix m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[size_t(r)][size_t(c)] = v[size_t(r * 4 + c)];
  return Transform(m);
}

}  // namespace

const char* ObjectTagName(ObjectTag t) {
  switch (t) {
    case ObjectTag::kScene: return "scene";
    case ObjectTag::kMesh: return "mesh";
    case ObjectTag::kBsdf: return "bsdf";
    case ObjectTag::kEmitter: return "emitter";
    case ObjectTag::kCamera: return "camera";
    case ObjectTag::kIntegrator: return "integrator";
    case ObjectTag::kSampler: return "sampler";
    case ObjectTag::kRFilter: return "rfilter";
    case ObjectTag::kTest: return "test";
    case ObjectTag::kTexture: return "texture";
  }
  return "unknown";
}

XmlObject ParseXmlTree(const std::string& xml, const std::string& fileName) {
  TreeParser parser(xml, fileName);
  return parser.ParseRoot();
}

}  // namespace wf
