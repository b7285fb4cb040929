#include "cassie_irl/model/model_adapter.h"

#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/cassie_layout.h"

namespace cassie_irl::model {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

constexpr const char* kFormat = "cassie_irl_model_map_v1";

enum class Kind { kBody, kJoint, kGeom, kSite, kActuator, kSensor, kEquality };

const char* label(Kind k) {
  switch (k) {
    case Kind::kBody:
      return "body";
    case Kind::kJoint:
      return "joint";
    case Kind::kGeom:
      return "geom";
    case Kind::kSite:
      return "site";
    case Kind::kActuator:
      return "actuator";
    case Kind::kSensor:
      return "sensor";
    case Kind::kEquality:
      return "equality constraint";
  }
  return "?";
}

std::string nameOf(const XMLElement* e) {
  const char* n = e->Attribute("name");
  return n ? n : "";
}

// the elements that define named objects, by kind, in document order; <default> classes hold
// elements of the same tags that define nothing, and <joint> inside <equality> or <tendon> refers
std::map<Kind, std::vector<XMLElement*>> collect(XMLElement* root) {
  std::map<Kind, std::vector<XMLElement*>> out;
  std::vector<XMLElement*> stack = {root};
  while (!stack.empty()) {
    XMLElement* e = stack.back();
    stack.pop_back();
    const std::string parent = e->Name();
    std::vector<XMLElement*> children;
    for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) children.push_back(c);
    for (XMLElement* c : children) {
      const std::string tag = c->Name();
      if (parent == "body" || parent == "worldbody") {
        if (tag == "body")
          out[Kind::kBody].push_back(c);
        else if (tag == "joint" || tag == "freejoint")
          out[Kind::kJoint].push_back(c);
        else if (tag == "geom")
          out[Kind::kGeom].push_back(c);
        else if (tag == "site")
          out[Kind::kSite].push_back(c);
      } else if (parent == "actuator") {
        out[Kind::kActuator].push_back(c);
      } else if (parent == "sensor") {
        out[Kind::kSensor].push_back(c);
      } else if (parent == "equality") {
        out[Kind::kEquality].push_back(c);
      }
    }
    if (parent == "default") continue;
    // depth first in document order: push in reverse
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  return out;
}

XMLElement* findNamed(const std::vector<XMLElement*>& v, const std::string& name) {
  for (XMLElement* e : v) {
    if (nameOf(e) == name) return e;
  }
  return nullptr;
}

// the default class a geom uses: its own class attribute, else the nearest childclass above it
std::string classOf(const XMLElement* e) {
  if (const char* c = e->Attribute("class")) return c;
  for (const XMLNode* p = e->Parent(); p && p->ToElement(); p = p->Parent()) {
    if (const char* c = p->ToElement()->Attribute("childclass")) return c;
  }
  return "main";
}

std::string joinNumbers(const std::vector<double>& v) {
  std::ostringstream out;
  out << std::setprecision(17);
  for (std::size_t i = 0; i < v.size(); ++i) out << (i ? " " : "") << v[i];
  return out.str();
}

std::string hex64(std::uint64_t h) {
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << h;
  return out.str();
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string defaultCacheDir() {
  if (const char* c = std::getenv("CASSIE_IRL_MODEL_CACHE"); c && *c) return c;
  if (const char* t = std::getenv("TMPDIR"); t && *t) return std::string(t) + "/cassie_irl_models";
  return "/tmp/cassie_irl_models";
}

void loadXml(XMLDocument& doc, const std::string& path, const std::string& what) {
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    const char* why = doc.ErrorStr();
    throw ModelError(what + " '" + path + "' cannot be read as XML: " + std::string(why ? why : "unknown error") +
                     " (check the path and that the file is an MJCF model)");
  }
  if (!doc.RootElement() || std::string(doc.RootElement()->Name()) != "mujoco") {
    throw ModelError(what + " '" + path + "' is not an MJCF model (its root element is not <mujoco>)");
  }
}

// replaces every <include file=.../> by the included file's top-level elements, as MuJoCo does
// (paths relative to the main model's folder), so the generated file needs none of them
void inlineIncludes(XMLDocument& doc, XMLElement* e, const fs::path& dir, int depth) {
  if (depth > 20) throw ModelError("model includes nest deeper than 20 levels (an include cycle?)");
  for (XMLElement* c = e->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    if (std::string(c->Name()) == "include") {
      const char* file = c->Attribute("file");
      if (!file) throw ModelError("an <include> of the model has no file attribute");
      const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : dir / file;
      XMLDocument inc;
      loadXml(inc, p.string(), "the file included by the model");
      XMLNode* at = c;
      for (const XMLElement* k = inc.RootElement()->FirstChildElement(); k; k = k->NextSiblingElement()) {
        XMLNode* copy = k->DeepClone(&doc);
        e->InsertAfterChild(at, copy);
        at = copy;
        if (copy->ToElement()) inlineIncludes(doc, copy->ToElement(), dir, depth + 1);
      }
      e->DeleteChild(c);
    } else {
      inlineIncludes(doc, c, dir, depth);
    }
    c = next;
  }
}

// reference attributes and the kind of object they name (objname / refname depend on objtype)
std::optional<Kind> refKind(const std::string& attr) {
  static const std::map<std::string, Kind> kRefs = {
      {"body", Kind::kBody},      {"body1", Kind::kBody},          {"body2", Kind::kBody},
      {"target", Kind::kBody},    {"joint", Kind::kJoint},         {"joint1", Kind::kJoint},
      {"joint2", Kind::kJoint},   {"jointinparent", Kind::kJoint}, {"geom", Kind::kGeom},
      {"geom1", Kind::kGeom},     {"geom2", Kind::kGeom},          {"site", Kind::kSite},
      {"site1", Kind::kSite},     {"site2", Kind::kSite},          {"sidesite", Kind::kSite},
      {"cranksite", Kind::kSite}, {"slidersite", Kind::kSite},     {"actuator", Kind::kActuator}};
  const auto it = kRefs.find(attr);
  if (it == kRefs.end()) return std::nullopt;
  return it->second;
}

std::optional<Kind> objKind(const char* type) {
  if (!type) return std::nullopt;
  const std::string t = type;
  if (t == "body" || t == "xbody") return Kind::kBody;
  if (t == "joint") return Kind::kJoint;
  if (t == "geom") return Kind::kGeom;
  if (t == "site") return Kind::kSite;
  if (t == "actuator") return Kind::kActuator;
  return std::nullopt;
}

using Renames = std::map<Kind, std::map<std::string, std::string>>;

void renameReferences(XMLElement* e, const Renames& renames) {
  if (std::string(e->Name()) != "default") {
    std::vector<std::pair<std::string, std::string>> changes;
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string attr = a->Name();
      std::optional<Kind> kind;
      if (attr == "objname")
        kind = objKind(e->Attribute("objtype"));
      else if (attr == "refname")
        kind = objKind(e->Attribute("reftype"));
      else
        kind = refKind(attr);
      if (!kind) continue;
      const auto k = renames.find(*kind);
      if (k == renames.end()) continue;
      const auto it = k->second.find(a->Value());
      if (it != k->second.end()) changes.emplace_back(attr, it->second);
    }
    for (const auto& [attr, value] : changes) e->SetAttribute(attr.c_str(), value.c_str());
  }
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) renameReferences(c, renames);
}

std::vector<double> numbers(const YAML::Node& n, std::size_t size_lo, std::size_t size_hi, const std::string& what,
                            const std::string& file) {
  std::vector<double> v;
  try {
    v = n.as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw ConfigError("name map '" + file + "': " + what + " must be a list of numbers");
  }
  if (v.size() < size_lo || v.size() > size_hi) {
    throw ConfigError("name map '" + file + "': " + what + " must have " + std::to_string(size_lo) +
                      (size_hi != size_lo ? "-" + std::to_string(size_hi) : "") + " numbers, got " +
                      std::to_string(v.size()));
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw ConfigError("name map '" + file + "': " + what + " holds a non-finite number");
  }
  return v;
}

// the project names a map section may give (empty: any name, e.g. bodies the project does not
// look up but a user may want to name alike)
std::set<std::string> allowedKeys(Kind k) {
  std::set<std::string> s;
  switch (k) {
    case Kind::kJoint:
      s.insert("pelvis");
      for (auto n : kJointNames) s.insert(std::string(n));
      for (auto n : kClosedChainJoints) s.insert(n);
      break;
    case Kind::kActuator:
      for (auto n : kMotorNames) s.insert(std::string(n));
      break;
    case Kind::kSite:
      for (auto n : kSiteNames) s.insert(n);
      break;
    case Kind::kSensor:
      for (const SensorSpec& n : kSensors) s.insert(n.name);
      break;
    default:
      break;
  }
  return s;
}

struct Adapter {
  std::string foreign, map_file;
  XMLDocument doc;
  std::map<Kind, std::vector<XMLElement*>> defs;
  std::vector<std::string> errors;
  Renames renames;
  // (element, new name) for every element the map names, applied after all lookups succeeded
  std::vector<std::pair<XMLElement*, std::string>> named;
  struct NewSite {
    XMLElement* body;
    std::string name;
    YAML::Node spec;
  };
  std::vector<NewSite> new_sites;

  void error(const std::string& e) { errors.push_back(e); }

  XMLElement* foreignBody(const YAML::Node& n, const char* key, const std::string& where) {
    if (!n[key]) {
      error(where + " needs '" + key + "' (a body of the model)");
      return nullptr;
    }
    const std::string b = n[key].as<std::string>();
    XMLElement* e = findNamed(defs[Kind::kBody], b);
    if (!e) error(where + ": the model has no body named '" + b + "'");
    return e;
  }

  void section(const YAML::Node& root, const char* key, Kind kind) {
    const YAML::Node sec = root[key];
    if (!sec) return;
    if (!sec.IsMap())
      throw ConfigError("name map '" + map_file + "': " + key + " must be a map of project name: model name");
    const std::set<std::string> allowed = allowedKeys(kind);
    for (const auto& kv : sec) {
      const std::string project = kv.first.as<std::string>();
      const std::string where = std::string(key) + "." + project;
      if (!allowed.empty() && !allowed.count(project)) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        error(where + ": '" + project + "' is not a " + label(kind) + " name cassie_irl uses (valid: " + list + ")");
        continue;
      }
      const YAML::Node v = kv.second;
      if (v.IsScalar()) {
        const std::string theirs = v.as<std::string>();
        XMLElement* e = findNamed(defs[kind], theirs);
        if (!e) {
          error(where + ": the model has no " + std::string(label(kind)) + " named '" + theirs + "'");
          continue;
        }
        if (theirs != project) renames[kind][theirs] = project;
        named.emplace_back(e, project);
      } else if (v.IsMap() && kind == Kind::kGeom) {
        checkKeys(v, {"body", "class", "index"}, map_file, where + ".");
        XMLElement* body = foreignBody(v, "body", where);
        if (!body) continue;
        std::vector<XMLElement*> found;
        for (XMLElement* g : defs[Kind::kGeom]) {
          if (g->Parent() != body) continue;
          if (v["class"] && classOf(g) != v["class"].as<std::string>()) continue;
          found.push_back(g);
        }
        const int index = v["index"] ? v["index"].as<int>() : -1;
        if (index < 0 && found.size() != 1) {
          error(where + ": body '" + nameOf(body) + "' has " + std::to_string(found.size()) + " geoms" +
                (v["class"] ? " of class '" + v["class"].as<std::string>() + "'" : std::string()) +
                "; name one with class or index (the n-th, from 0)");
          continue;
        }
        if (index >= static_cast<int>(found.size())) {
          error(where + ": body '" + nameOf(body) + "' has only " + std::to_string(found.size()) + " such geoms");
          continue;
        }
        XMLElement* g = found[index < 0 ? 0 : index];
        if (!nameOf(g).empty()) renames[kind][nameOf(g)] = project;
        named.emplace_back(g, project);
      } else if (v.IsMap() && kind == Kind::kEquality) {
        checkKeys(v, {"body1", "body2"}, map_file, where + ".");
        XMLElement* b1 = foreignBody(v, "body1", where);
        XMLElement* b2 = foreignBody(v, "body2", where);
        if (!b1 || !b2) continue;
        const std::string n1 = nameOf(b1), n2 = nameOf(b2);
        std::vector<XMLElement*> found;
        for (XMLElement* q : defs[Kind::kEquality]) {
          const char* a = q->Attribute("body1");
          const char* b = q->Attribute("body2");
          if (!a || !b) continue;
          if ((n1 == a && n2 == b) || (n1 == b && n2 == a)) found.push_back(q);
        }
        if (found.size() != 1) {
          error(where + ": the model has " + std::to_string(found.size()) + " equality constraints between '" + n1 +
                "' and '" + n2 + "' (expected one)");
          continue;
        }
        if (!nameOf(found[0]).empty()) renames[kind][nameOf(found[0])] = project;
        named.emplace_back(found[0], project);
      } else if (v.IsMap() && kind == Kind::kSite) {
        checkKeys(v, {"body", "pos", "quat", "type", "size"}, map_file, where + ".");
        XMLElement* body = foreignBody(v, "body", where);
        if (!v["pos"]) error(where + " needs pos (the site's position in the body's frame, m)");
        if (!body || !v["pos"]) continue;
        numbers(v["pos"], 3, 3, where + ".pos", map_file);
        if (v["quat"]) numbers(v["quat"], 4, 4, where + ".quat", map_file);
        if (v["size"]) numbers(v["size"], 1, 3, where + ".size", map_file);
        new_sites.push_back({body, project, v});
      } else {
        error(where + ": expected the model's " + std::string(label(kind)) + " name" +
              (kind == Kind::kGeom       ? " or {body, class, index}"
               : kind == Kind::kEquality ? " or {body1, body2}"
               : kind == Kind::kSite     ? " or {body, pos[, quat, type, size]}"
                                         : ""));
      }
    }
  }

  void absolutiseAssets(const fs::path& dir) {
    std::string meshdir, texturedir;
    std::vector<XMLElement*> compilers;
    for (XMLElement* c = doc.RootElement()->FirstChildElement("compiler"); c; c = c->NextSiblingElement("compiler")) {
      compilers.push_back(c);
      if (const char* m = c->Attribute("meshdir")) meshdir = m;
      if (const char* t = c->Attribute("texturedir")) texturedir = t;
    }
    auto absDir = [&](const std::string& d) {
      const fs::path p = d.empty() ? dir : (fs::path(d).is_absolute() ? fs::path(d) : dir / d);
      return p.lexically_normal();
    };
    const fs::path mesh_abs = absDir(meshdir), tex_abs = absDir(texturedir);
    for (XMLElement* c : compilers) {
      if (c->Attribute("meshdir")) c->SetAttribute("meshdir", mesh_abs.string().c_str());
      if (c->Attribute("texturedir")) c->SetAttribute("texturedir", tex_abs.string().c_str());
    }
    static const char* kFileAttrs[] = {"file", "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback"};
    for (XMLElement* a = doc.RootElement()->FirstChildElement("asset"); a; a = a->NextSiblingElement("asset")) {
      for (XMLElement* e = a->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string tag = e->Name();
        const fs::path& base = tag == "texture" ? tex_abs : mesh_abs;
        for (const char* attr : kFileAttrs) {
          const char* f = e->Attribute(attr);
          if (!f) continue;
          const fs::path p = (fs::path(f).is_absolute() ? fs::path(f) : base / f).lexically_normal();
          std::error_code ec;
          if (!fs::is_regular_file(p, ec)) {
            error("the model's asset " + tag + " '" + nameOf(e) + "' (" + attr + "=\"" + f +
                  "\") is missing: " + p.string() + " does not exist (" +
                  (tag == "texture" ? "texturedir" : "meshdir") + " '" + (tag == "texture" ? texturedir : meshdir) +
                  "' relative to the model's folder " + dir.string() + "); put the model's asset files back beside it");
          }
          e->SetAttribute(attr, p.string().c_str());
        }
      }
    }
  }

  void addSensors() {
    std::set<std::string> present;
    auto now = collect(doc.RootElement());
    for (XMLElement* s : now[Kind::kSensor]) present.insert(nameOf(s));
    XMLElement* section = nullptr;
    for (XMLElement* s = doc.RootElement()->FirstChildElement("sensor"); s; s = s->NextSiblingElement("sensor")) {
      section = s;
    }
    for (const SensorSpec& spec : kSensors) {
      if (present.count(spec.name)) continue;
      if (!section) section = doc.RootElement()->InsertNewChildElement("sensor");
      XMLElement* e = section->InsertNewChildElement(spec.element);
      e->SetAttribute("name", spec.name);
      if (std::string(spec.attr) == "objname") e->SetAttribute("objtype", "site");
      e->SetAttribute(spec.attr, spec.object);
    }
  }

  std::string throwIfErrors(const std::string& stage) {
    if (errors.empty()) return "";
    std::string msg = "cannot adapt the Cassie model '" + foreign + "' with the name map '" + map_file + "' (" + stage +
                      "), " + std::to_string(errors.size()) + " problem" + (errors.size() > 1 ? "s" : "") + ":";
    for (const std::string& e : errors) msg += "\n  - " + e;
    msg +=
        "\nKeys of the name map are the project's names, values the model's own names (model/model_adapter.h "
        "documents the format; config/models/menagerie_cassie_map.yaml is an example).";
    throw ModelError(msg);
  }
};

}  // namespace

std::string adaptCassieMjcf(const std::string& foreign_mjcf, const std::string& name_map,
                            const ModelAdapterOptions& options) {
  Adapter a;
  a.foreign = foreign_mjcf;
  a.map_file = name_map;
  std::error_code ec;
  if (!fs::is_regular_file(foreign_mjcf, ec)) {
    throw ModelError("the Cassie model '" + foreign_mjcf +
                     "' (model_path, with model_map set) does not exist; give "
                     "the path of the robot's MJCF file (not a scene: the project adds its own)");
  }
  if (!fs::is_regular_file(name_map, ec)) {
    throw ConfigError("name map '" + name_map +
                      "' (model_map) does not exist; give a YAML name map such as "
                      "config/models/menagerie_cassie_map.yaml");
  }
  YAML::Node map;
  try {
    map = YAML::LoadFile(name_map);
  } catch (const YAML::Exception& e) {
    throw ConfigError("name map '" + name_map + "' is not valid YAML: " + e.what());
  }
  if (!map.IsMap()) throw ConfigError("name map '" + name_map + "' must be a YAML map (see model/model_adapter.h)");
  checkKeys(map, {"format", "description", "joints", "bodies", "actuators", "geoms", "equalities", "sites", "sensors"},
            name_map);
  if (map["format"] && map["format"].as<std::string>() != kFormat) {
    throw ConfigError("name map '" + name_map + "': format '" + map["format"].as<std::string>() +
                      "' is not the one this build reads (" + kFormat + ")");
  }

  const fs::path dir = fs::absolute(foreign_mjcf, ec).parent_path();
  loadXml(a.doc, foreign_mjcf, "the Cassie model");
  inlineIncludes(a.doc, a.doc.RootElement(), dir, 0);
  a.defs = collect(a.doc.RootElement());
  try {
    a.section(map, "bodies", Kind::kBody);
    a.section(map, "joints", Kind::kJoint);
    a.section(map, "actuators", Kind::kActuator);
    a.section(map, "geoms", Kind::kGeom);
    a.section(map, "equalities", Kind::kEquality);
    a.section(map, "sites", Kind::kSite);
    a.section(map, "sensors", Kind::kSensor);
  } catch (const YAML::Exception& e) {
    throw ConfigError("name map '" + name_map + "': a value has the wrong type (" + e.what() + ")");
  }
  a.absolutiseAssets(dir);
  a.throwIfErrors("reading the map");

  // names, then the references to them (the light that follows the pelvis, the equality
  // constraints' bodies, the actuators' joints, the sensors' sites)
  for (auto& [e, name] : a.named) e->SetAttribute("name", name.c_str());
  renameReferences(a.doc.RootElement(), a.renames);
  for (const Adapter::NewSite& s : a.new_sites) {
    XMLElement* site = a.doc.NewElement("site");
    site->SetAttribute("name", s.name.c_str());
    site->SetAttribute("pos", joinNumbers(s.spec["pos"].as<std::vector<double>>()).c_str());
    if (s.spec["quat"]) site->SetAttribute("quat", joinNumbers(s.spec["quat"].as<std::vector<double>>()).c_str());
    if (s.spec["type"]) site->SetAttribute("type", s.spec["type"].as<std::string>().c_str());
    if (s.spec["size"]) site->SetAttribute("size", joinNumbers(s.spec["size"].as<std::vector<double>>()).c_str());
    s.body->InsertEndChild(site);
  }
  // the pelvis's free joint is the state's first joint; named, the trajectory file can name it
  auto defs = collect(a.doc.RootElement());
  if (XMLElement* pelvis = findNamed(defs[Kind::kBody], std::string(kPelvisLink))) {
    for (XMLElement* j = pelvis->FirstChildElement(); j; j = j->NextSiblingElement()) {
      const std::string tag = j->Name();
      const bool free = tag == "freejoint" || (tag == "joint" && j->Attribute("type", "free"));
      if (free && nameOf(j).empty()) j->SetAttribute("name", std::string(kPelvisLink).c_str());
    }
  }
  a.addSensors();
  // one name per object of a kind: a foreign element left with a project name would shadow the
  // renamed one
  defs = collect(a.doc.RootElement());
  for (const auto& [kind, elements] : defs) {
    std::set<std::string> seen;
    for (const XMLElement* e : elements) {
      const std::string n = nameOf(e);
      if (!n.empty() && !seen.insert(n).second) {
        a.error("two " + std::string(label(kind)) + "s are named '" + n +
                "' after renaming (the model has one of that name already: map it to another name or leave it out)");
      }
    }
  }
  a.throwIfErrors("renaming");

  XMLDocument out;
  if (options.scene_path.empty()) {
    a.doc.DeepCopy(&out);
  } else {
    loadXml(out, options.scene_path, "the scene");
    XMLElement* root = out.RootElement();
    XMLElement* include = root->FirstChildElement("include");
    if (!include) {
      throw ModelError("the scene '" + options.scene_path +
                       "' has no <include> of the robot to replace (the "
                       "project's urdf/scene.xml includes cassie.xml)");
    }
    XMLNode* at = include;
    for (const XMLElement* k = a.doc.RootElement()->FirstChildElement(); k; k = k->NextSiblingElement()) {
      XMLNode* copy = k->DeepClone(&out);
      root->InsertAfterChild(at, copy);
      at = copy;
    }
    root->DeleteChild(include);
    // the weld holds the pelvis exactly at the gantry frame: without relpose MuJoCo keeps the
    // offset of the file's pose (qpos0), so a pelvis body placed at 1.1 m hung 0.1 m high
    for (XMLElement* eq = root->FirstChildElement("equality"); eq; eq = eq->NextSiblingElement("equality")) {
      for (XMLElement* w = eq->FirstChildElement("weld"); w; w = w->NextSiblingElement("weld")) {
        if (nameOf(w) == "gantry") w->SetAttribute("relpose", "0 0 0 1 0 0 0");
      }
    }
  }
  tinyxml2::XMLPrinter printer;
  out.Print(&printer);
  return "<!-- Generated by cassie_irl's model adapter (model/model_adapter.h) from the Cassie model\n     " +
         fs::absolute(foreign_mjcf, ec).lexically_normal().string() + "\n     with the name map " +
         fs::absolute(name_map, ec).lexically_normal().string() +
         (options.scene_path.empty() ? std::string() : "\n     in the scene " + options.scene_path) +
         ".\n     Rebuilt from those files on each load; do not edit. -->\n" + printer.CStr();
}

std::string adaptCassieModel(const std::string& foreign_mjcf, const std::string& name_map,
                             const ModelAdapterOptions& options) {
  const std::string xml = adaptCassieMjcf(foreign_mjcf, name_map, options);
  const fs::path dir = options.cache_dir.empty() ? fs::path(defaultCacheDir()) : fs::path(options.cache_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw IoError("cannot create the model cache folder '" + dir.string() + "': " + ec.message() +
                  "; set CASSIE_IRL_MODEL_CACHE (or TMPDIR) to a writable folder");
  }
  // named by the content: a changed model, map or scene gives a new file, the same ones reuse it
  const fs::path path = dir / (hex64(fnv1a(xml)) + ".xml");
  bool same = false;
  if (fs::is_regular_file(path, ec) && fs::file_size(path, ec) == xml.size()) {
    std::ifstream in(path, std::ios::binary);
    std::string have((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    same = have == xml;
  }
  if (!same) writeFileAtomic(path.string(), xml);
  return path.string();
}

}  // namespace cassie_irl::model
