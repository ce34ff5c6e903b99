#pragma once
// Every edit of the scene is a Command (after three.js editor's commands): it names its target
// by path or light id, never by pointer; apply() captures what undo() needs to restore; a slider
// drag merges into one command; toJson() is the command's session event.
#include "phong/core/json_place.h"
#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace phong {

class Command {
public:
    virtual ~Command() = default;

    // Applies the edit. Throws InputError (and leaves the scene as it was) when the target is
    // missing or the value is refused.
    virtual void apply(Scene& scene) = 0;
    // Restores what apply() changed. Only called right after apply() or redo's re-apply.
    virtual void undo(Scene& scene) = 0;
    // Absorbs `next`, a later edit of the same target, so a drag is one undo step. The merged
    // command's apply() must already have been run on the scene by the caller.
    virtual bool mergeWith(const Command& /*next*/) { return false; }
    // The session event; OBJ and preset paths are written relative to `baseDir`.
    virtual Json toJson(const std::filesystem::path& baseDir) const = 0;
    // A short line for the history list ("Set material.kd = 0.7").
    virtual std::string label() const = 0;
    virtual std::unique_ptr<Command> clone() const = 0;
    // A change of how the scene is looked at (isViewPath()): recorded, but not an undo step.
    virtual bool changesViewOnly() const { return false; }
};

// Sets one property path (see property_path.h) to a value.
class SetPropertyCommand final : public Command {
public:
    SetPropertyCommand(std::string path, Json value, JsonContext context = {});
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    bool mergeWith(const Command& next) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override;
    // The label with a surface colour's value as the panels show it under `colours` (sRGB numbers
    // under sRGB output, marked so); other values as label() writes them.
    std::string labelShowingColoursIn(OutputEncoding colours) const;
    std::unique_ptr<Command> clone() const override { return std::make_unique<SetPropertyCommand>(*this); }
    bool changesViewOnly() const override;

    const std::string& path() const { return path_; }
    const Json& value() const { return value_; }

private:
    std::string path_;
    Json value_;
    Json previous_;
    JsonContext context_; // where relative paths in the value are taken from
};

class AddLightCommand final : public Command {
public:
    explicit AddLightCommand(Light light) : light_(std::move(light)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override { return "Add light " + light_.id; }
    std::unique_ptr<Command> clone() const override { return std::make_unique<AddLightCommand>(*this); }

private:
    Light light_;
};

class RemoveLightCommand final : public Command {
public:
    explicit RemoveLightCommand(std::string id) : id_(std::move(id)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override { return "Remove light " + id_; }
    std::unique_ptr<Command> clone() const override { return std::make_unique<RemoveLightCommand>(*this); }

private:
    std::string id_;
    Light removed_;
    std::size_t index_ = 0;
};

// Replaces one material of the scene (all its fields, the name included; the id stays).
// `sourceFile` (optional) is kept so a recorded session can refer to the preset file rather than
// inline it.
class LoadPresetCommand final : public Command {
public:
    LoadPresetCommand(std::string materialId, Material material, std::filesystem::path sourceFile = {})
        : id_(std::move(materialId)), material_(std::move(material)), sourceFile_(std::move(sourceFile)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override { return "Load preset " + material_.name + " into " + id_; }
    std::unique_ptr<Command> clone() const override { return std::make_unique<LoadPresetCommand>(*this); }

    const std::string& materialId() const { return id_; }
    const Material& material() const { return material_; }

private:
    std::string id_;
    Material material_;
    std::filesystem::path sourceFile_;
    Material previous_;
};

// How a LoadModelCommand treats what the scene held for the previous model.
enum class ModelMaterials {
    // The model's materials join the scene's: ids the scene already has keep the scene's values,
    // the transform stays. What a load_model event without "fresh" means (sessions of version 1 and 2).
    Join,
    // The model starts from its own: the scene's materials become the model's (its "default"
    // too, where its MTL has one: the file's id wins over the editor's), plus the scene's
    // "default" when the model brings none; the transform is reset. Opening a model in the
    // --render --model, and a load_model event with "fresh": true and no "replaces_model".
    Fresh,
    // Fresh, and what the previous model brought goes with it while what the user made stays:
    // the user's materials (not Material::fromModel) stay beside the model's; a "default" the
    // model file gave becomes the starter's, one the user made stays; lights it brought
    // (Light::fromModel) go, and when none of the user's are left the starter's two come back.
    // What the model brings is marked as brought. Opening a model in the editor; a load_model
    // event with "fresh": true and "replaces_model": true.
    Replace,
};

// Sets the model; with its materials (modelMaterials()) as `policy` says. The old model's part
// assignments go. With Fresh, lights the model brings (modelLights(), a glTF file's) replace the
// scene's; none leaves them. One undo step for all of it.
class LoadModelCommand final : public Command {
public:
    explicit LoadModelCommand(ModelSource model, MaterialMap materials = {}, ModelMaterials policy = ModelMaterials::Join,
                              std::vector<Light> lights = {})
        : model_(std::move(model)), materials_(std::move(materials)), policy_(policy), lights_(std::move(lights)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override;
    std::unique_ptr<Command> clone() const override { return std::make_unique<LoadModelCommand>(*this); }

    const ModelSource& model() const { return model_; }
    ModelMaterials policy() const { return policy_; }

private:
    ModelSource model_;
    MaterialMap materials_;
    ModelMaterials policy_;
    std::vector<Light> lights_;
    std::vector<Light> previousLights_;
    ModelSource previous_;
    PartAssignment previousAssign_;
    std::vector<std::string> added_;
    MaterialMap previousMaterials_; // Fresh: what the scene had
    Transform previousTransform_;
};

// Adds a material under a new id (create, duplicate).
class AddMaterialCommand final : public Command {
public:
    AddMaterialCommand(std::string id, Material material) : id_(std::move(id)), material_(std::move(material)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override { return "Add material " + id_; }
    std::unique_ptr<Command> clone() const override { return std::make_unique<AddMaterialCommand>(*this); }

private:
    std::string id_;
    Material material_;
};

// Removes a material; the parts assigned to it are assigned to `replacement` instead. (Parts that
// take it by their own material name are makeDeleteMaterial's to reassign first.)
class RemoveMaterialCommand final : public Command {
public:
    RemoveMaterialCommand(std::string id, std::string replacement)
        : id_(std::move(id)), replacement_(std::move(replacement)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override { return "Remove material " + id_; }
    std::unique_ptr<Command> clone() const override { return std::make_unique<RemoveMaterialCommand>(*this); }

private:
    std::string id_, replacement_;
    Material removed_;
    std::vector<std::string> reassigned_;
};

// Several edits as one undo step and one session event ("group").
class CompositeCommand final : public Command {
public:
    CompositeCommand(std::string label, std::vector<std::unique_ptr<Command>> commands)
        : label_(std::move(label)), commands_(std::move(commands)) {}
    CompositeCommand(const CompositeCommand& other);
    // All or nothing: when one edit throws, those before it are undone.
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override { return label_; }
    std::unique_ptr<Command> clone() const override { return std::make_unique<CompositeCommand>(*this); }

    std::size_t size() const { return commands_.size(); }

private:
    std::string label_;
    std::vector<std::unique_ptr<Command>> commands_;
};

// The edits that turn `from` into `to`: one "set" per top-level key that differs.
std::vector<std::unique_ptr<Command>> sceneDifference(const Scene& from, const Scene& to);

// Deleting material `id`: every part of `parts` drawn with it is assigned `replacement`, then the
// material is removed. One undo step.
std::unique_ptr<Command> makeDeleteMaterial(const Scene& scene, std::span<const MeshPart> parts, const std::string& id,
                                            const std::string& replacement);

// Reads a command from its session event ({"op": "set", ...}). Not for undo, redo and snapshot,
// which are session steps rather than edits. Preset files named by "file" are read here, relative
// to the context's baseDir, and so are the materials of a load_model's OBJ. In a version-1 file
// (readsOneMaterial), "material[.<field>]" paths mean the default material's and load_preset
// replaces it; later versions name the material.
std::unique_ptr<Command> commandFromJson(const Json& event, const Place& place);

} // namespace phong
