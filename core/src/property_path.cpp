#include "phong/core/property_path.h"

#include "phong/core/scene_json.h"

namespace phong {
namespace {

struct ParsedPath {
    std::string_view section; // "material", "lights", ...
    std::string_view lightId; // for lights.<id>[.<field>]
    std::string_view field;   // empty when the path names a whole section or light
};

ParsedPath parse(std::string_view path, const Place& place) {
    ParsedPath p;
    const auto dot = path.find('.');
    p.section = path.substr(0, dot);
    std::string_view rest = dot == std::string_view::npos ? std::string_view{} : path.substr(dot + 1);
    if (p.section == "lights" && !rest.empty()) {
        const auto dot2 = rest.find('.');
        p.lightId = rest.substr(0, dot2);
        rest = dot2 == std::string_view::npos ? std::string_view{} : rest.substr(dot2 + 1);
        if (p.lightId.empty()) place.fail(quote(path) + ": missing light id");
    }
    if (rest.find('.') != std::string_view::npos) place.fail("unknown property " + quote(path));
    p.field = rest;
    return p;
}

// The JSON of one scene section; relative paths are not wanted here, so baseDir is empty.
Json sectionJson(const Scene& scene, std::string_view section, const Place& place) {
    const Json all = toJson(scene, {});
    const Json* s = member(all, section);
    if (!s) place.fail("unknown property " + quote(section));
    return *s;
}

std::size_t lightIndex(const Scene& scene, std::string_view id, const Place& place) {
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].id == id) return i;
    place.fail("no light with id " + quote(id));
}

// Puts `value` at `field` of `object`, refusing fields the object does not have.
void replaceField(Json& object, std::string_view field, const Json& value, std::string_view path, const Place& place) {
    if (!object.is_object() || !member(object, field)) place.fail("unknown property " + quote(path));
    object[std::string(field)] = value;
}

} // namespace

Json getProperty(const Scene& scene, std::string_view path, const Place& place) {
    const ParsedPath p = parse(path, place);
    if (!p.lightId.empty()) {
        Json light = toJson(scene.lights[lightIndex(scene, p.lightId, place)]);
        if (p.field.empty()) return light;
        if (!member(light, p.field)) place.fail("unknown property " + quote(path));
        return light[std::string(p.field)];
    }
    Json section = sectionJson(scene, p.section, place);
    if (p.field.empty()) return section;
    if (!section.is_object() || !member(section, p.field))
        place.fail("unknown property " + quote(path));
    return section[std::string(p.field)];
}

void setProperty(Scene& scene, std::string_view path, const Json& value, const Place& place) {
    const ParsedPath p = parse(path, place);
    if (!p.lightId.empty()) {
        const std::size_t index = lightIndex(scene, p.lightId, place);
        Json light = toJson(scene.lights[index]);
        if (p.field.empty()) {
            light = value;
        } else {
            if (p.field == "id") place.fail("a light's id cannot be changed");
            replaceField(light, p.field, value, path, place);
        }
        PointLight updated = lightFromJson(light, place);
        if (updated.id != p.lightId) place.fail("a light's id cannot be changed");
        scene.lights[index] = std::move(updated);
        return;
    }
    Json section = sectionJson(scene, p.section, place);
    if (p.field.empty()) {
        section = value;
    } else {
        replaceField(section, p.field, value, path, place);
    }
    // Re-reading the scene with only this section given reuses every validation rule; the other
    // sections keep their values (they are the defaults of the read).
    Json wrapper = Json::object();
    wrapper[std::string(p.section)] = section;
    scene = sceneFromJson(wrapper, place, scene);
}

} // namespace phong
