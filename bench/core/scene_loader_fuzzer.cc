// libFuzzer target of the YAML loaders of untrusted world files: the scene
// loader (SceneFromYaml, as `actsee plan --scene` reads scenarios/*.yaml)
// and the catalog, shelf and camera loaders. The first byte picks the
// loader, the rest is the file. Any input must load into a valid value or
// throw InputError with one line; anything else (a crash, another
// exception, a sanitizer report) aborts. Seeded with the shipped files.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "bench/fuzz/seed_corpus.h"
#include "core/catalog.h"
#include "core/error.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "core/yaml/world_files.h"
#include "core/yaml/yaml_fields.h"

namespace {

enum Loader : char { kScene = 0, kCatalog = 1, kShelf = 2, kCamera = 3, kLoaders = 4 };

const std::string& Scratch() {
  static const std::string path = actsee::fuzz::ScratchPath("actsee-scene-fuzz", ".yaml");
  return path;
}

void WriteScratch(const std::string& text) {
  std::FILE* f = std::fopen(Scratch().c_str(), "wb");
  if (f == nullptr) std::abort();
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

void Load(Loader loader, const std::string& text) {
  static const actsee::core::Catalog catalog = actsee::core::Catalog::Default();
  static const actsee::core::Shelf shelf;
  std::string why;
  switch (loader) {
    case kScene: {
      const actsee::core::Scene scene = actsee::yaml::SceneFromYaml(
          actsee::yaml::ParseText(text, "fuzz"), "fuzz", catalog, shelf);
      // A scene that loads is one the planner may be given.
      if (!actsee::core::FindSceneProblems(scene, catalog, shelf,
                                           actsee::core::kInitialSceneMarginCm)
               .empty()) {
        std::abort();
      }
      break;
    }
    case kCatalog:
      WriteScratch(text);
      if (actsee::yaml::LoadCatalog(Scratch()).size() == 0) std::abort();
      break;
    case kShelf:
      WriteScratch(text);
      if (!actsee::yaml::LoadShelf(Scratch()).IsValid(&why)) std::abort();
      break;
    default:
      WriteScratch(text);
      if (!actsee::yaml::LoadCamera(Scratch()).IsValid(&why)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  actsee::fuzz::Seeds seeds;
  const std::string root = ACTSEE_SOURCE_DIR;
  for (int c = 1; c <= 8; ++c) {
    const std::string name = "case" + std::to_string(c) + ".yaml";
    seeds.push_back(
        {name, std::string(1, kScene) + actsee::fuzz::FileBytes(root + "/scenarios/" + name)});
  }
  seeds.push_back({"catalog", std::string(1, kCatalog) +
                                  actsee::fuzz::FileBytes(root + "/configs/catalog.yaml")});
  seeds.push_back(
      {"shelf", std::string(1, kShelf) + actsee::fuzz::FileBytes(root + "/configs/shelf.yaml")});
  seeds.push_back(
      {"camera", std::string(1, kCamera) + actsee::fuzz::FileBytes(root + "/configs/camera.yaml")});
  actsee::fuzz::WriteSeedsIfNew(*argc, *argv, seeds);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto loader = static_cast<Loader>(data[0] % kLoaders);
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    Load(loader, text);
  } catch (const actsee::InputError& e) {
    // The expected outcome for a malformed file: one line (main prints it so).
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
