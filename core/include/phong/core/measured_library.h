#pragma once
// The measured BRDFs a scene's materials name (Material::measured): one of the 100 shipped
// Neural-BRDF materials by name ("blue-metallic-paint"), or a MERL `.binary` file by path. Each
// is read and tabulated once (about 0.8 s for a network on this project's machine) and kept, so
// a renderer, the reference and the fit share one table per material.
#include "phong/core/material.h"
#include "phong/core/measured_brdf.h"

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// Whether `source` names a MERL file (by its ".binary" extension) rather than a shipped material.
bool isMerlFile(std::string_view source);

// The 100 shipped materials' names, sorted, read from data/measured/merl-nbrdf.json (embedded).
const std::vector<std::string>& shippedMeasuredNames();

// `material` drawn from the measured BRDF `source` (its `table`), its ambient term the table's
// directional albedo seen along the normal (ka Oa: what it reflects of a uniform ambient light),
// so the ambient light shows the measurement's colour.
Material measuredMaterial(Material material, std::string source, const MerlTable& table);

class MeasuredLibrary {
public:
    // The table for `source`: InputError for a name that is not shipped ("no shipped measured
    // material is called X; --list-measured names them") or a `.binary` file that cannot be read.
    std::shared_ptr<const MerlTable> table(std::string_view source);
    // Whether `source` was tabulated already (a call to table() then costs nothing).
    bool has(std::string_view source) const { return tables_.find(source) != tables_.end(); }

private:
    std::map<std::string, NeuralBrdf, std::less<>> networks_; // read on first use
    std::map<std::string, std::shared_ptr<const MerlTable>, std::less<>> tables_;
};

} // namespace phong
