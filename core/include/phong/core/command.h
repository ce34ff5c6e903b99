#pragma once
// Every edit of the scene is a Command (after three.js editor's commands): it names its target
// by path or light id, never by pointer; apply() captures what undo() needs to restore; a slider
// drag merges into one command; toJson() is the command's session event.
#include "phong/core/json_place.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <memory>
#include <string>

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
    std::unique_ptr<Command> clone() const override { return std::make_unique<SetPropertyCommand>(*this); }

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
    explicit AddLightCommand(PointLight light) : light_(std::move(light)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override { return "Add light " + light_.id; }
    std::unique_ptr<Command> clone() const override { return std::make_unique<AddLightCommand>(*this); }

private:
    PointLight light_;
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
    PointLight removed_;
    std::size_t index_ = 0;
};

// Replaces the whole material. `sourceFile` (optional) is kept so a recorded session can refer
// to the preset file rather than inline it.
class LoadPresetCommand final : public Command {
public:
    explicit LoadPresetCommand(Material material, std::filesystem::path sourceFile = {})
        : material_(std::move(material)), sourceFile_(std::move(sourceFile)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override { return "Load preset " + material_.name; }
    std::unique_ptr<Command> clone() const override { return std::make_unique<LoadPresetCommand>(*this); }

    const Material& material() const { return material_; }

private:
    Material material_;
    std::filesystem::path sourceFile_;
    Material previous_;
};

class LoadModelCommand final : public Command {
public:
    explicit LoadModelCommand(ModelSource model) : model_(std::move(model)) {}
    void apply(Scene& scene) override;
    void undo(Scene& scene) override;
    Json toJson(const std::filesystem::path& baseDir) const override;
    std::string label() const override;
    std::unique_ptr<Command> clone() const override { return std::make_unique<LoadModelCommand>(*this); }

    const ModelSource& model() const { return model_; }

private:
    ModelSource model_;
    ModelSource previous_;
};

// Reads a command from its session event ({"op": "set", ...}). Not for undo, redo and snapshot,
// which are session steps rather than edits. Preset files named by "file" are read here, relative
// to the context's baseDir.
std::unique_ptr<Command> commandFromJson(const Json& event, const Place& place);

} // namespace phong
