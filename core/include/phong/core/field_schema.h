#pragma once
// The one table of every editable field of a scene: its key (in files and property paths), the
// kind of value it holds and its range. The JSON readers clamp to it, the property paths resolve
// through it, the panels take their slider ranges from it, and docs/file-formats.md lists it (a
// test checks the docs against it). A field's default is the value its struct is built with
// (Material{}, Camera{}, ...): fieldDefault() reads it from there, so it is written once.
#include "phong/core/json_place.h"
#include "phong/core/scene.h"

#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>
#include <string_view>

namespace phong {

enum class FieldKind {
    Number, // one float, clamped into [min, max]
    Vec3,   // three floats, each clamped into [min, max]
    Bool,
    Text,   // a string, or {"hex": ...} for bytes that are not UTF-8
    Choice, // one name of `choices`
    Map,    // a texture map: a file name, or {"file": ..., options}; null: none (texture_map.h)
};

struct FieldSpec {
    std::string_view key;
    FieldKind kind;
    float min = -std::numeric_limits<float>::infinity();
    float max = std::numeric_limits<float>::infinity();
    std::string (*choices)() = nullptr; // Choice: the names, ", "-separated, from the enum's own table
    std::string_view meaning = {}; // one line for people: the docs and the panels' tooltips
    // A surface's colour (not a light's intensity): stored linear, shown and picked in the
    // scene's output encoding (sRGB numbers under sRGB output), by the panels and the History list.
    bool displayedColour = false;

    bool bounded() const { return min > -std::numeric_limits<float>::infinity(); }
};

// One field of a T: its spec and how to read and write it.
template <typename T>
struct Field {
    FieldSpec spec;
    Json (*get)(const T&);
    // Reads `value` into the object; InputError at `place` for a wrong type, a warning when clamped.
    void (*set)(T&, const Json& value, const Place& place, const FieldSpec& spec);
};

// The fields of each part of a scene, in the order files write them.
std::span<const Field<Material>> materialFields();
std::span<const Field<Light>> lightFields(); // all but "id", which is the light's key
std::span<const Field<Attenuation>> attenuationFields();
std::span<const Field<Transform>> transformFields();
std::span<const Field<Camera>> cameraFields();
std::span<const Field<Environment>> environmentFields();
// The scene's own values: ambient, shading, view, output, background.
std::span<const Field<Scene>> sceneFields();

template <typename T>
const Field<T>* findField(std::span<const Field<T>> fields, std::string_view key) {
    for (const Field<T>& f : fields)
        if (f.spec.key == key) return &f;
    return nullptr;
}

// The spec of `key` in a table; the key must be there (a typo in the editor's code is a bug, not input).
template <typename T>
const FieldSpec& fieldSpec(std::span<const Field<T>> fields, std::string_view key) {
    if (const Field<T>* f = findField(fields, key)) return f->spec;
    throw std::logic_error("no field " + std::string(key) + " in the schema");
}

// Every table by the section name the docs give it ("material", "lights[]", ...), for the docs test.
struct FieldSection {
    std::string_view name;
    std::vector<FieldSpec> specs;
    std::vector<Json> defaults;
};
std::vector<FieldSection> allFieldSections();

// The row docs/file-formats.md gives a field in its table: "| `materials.<id>.kd` | number | 0 to 1 | 0.8 |".
std::string fieldDocsRow(std::string_view section, const FieldSpec& spec, const Json& defaultValue);

// The JSON object of every field of `object`. A field whose value is null (a material's map it
// has not) is left out, so files without maps read as they always did.
template <typename T>
Json fieldsToJson(const T& object, std::span<const Field<T>> fields) {
    Json j = Json::object();
    for (const Field<T>& f : fields)
        if (Json v = f.get(object); !v.is_null()) j[std::string(f.spec.key)] = std::move(v);
    return j;
}

// Reads every field `value` has into `object`; other keys are the caller's to check.
template <typename T>
void readFields(T& object, const Json& value, const Place& place, std::span<const Field<T>> fields) {
    for (const Field<T>& f : fields)
        if (const Json* v = member(value, f.spec.key)) f.set(object, *v, place / f.spec.key, f.spec);
}

// The value readers the tables use, by the spec's range.
float readNumberField(const Json& value, const Place& place, const FieldSpec& spec);
glm::vec3 readVec3Field(const Json& value, const Place& place, const FieldSpec& spec);

} // namespace phong
