// The world (catalog, shelf, camera) as the JSON text a dataset stores in its
// attributes (catalog_json, shelf_json, camera_json; docs/dataset.md), and
// back: one writer and one reader of each.
#pragma once

#include <string>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/shelf.h"

namespace actsee::datagen {

// The world as JSON text (stored in the dataset's attributes).
std::string CatalogJson(const core::Catalog& catalog);
std::string ShelfJson(const core::Shelf& shelf);
std::string CameraJson(const core::Camera& camera);

// The catalog back from CatalogJson's text (a dataset's catalog_json), so
// that later stages decide by the catalog the data was made with.
// @throws InputError naming the field ("catalog_json: types[1].shape: ...").
core::Catalog CatalogFromJson(const std::string& text);
// The shelf and the camera back from ShelfJson's and CameraJson's text: the
// one reader of a dataset's shelf_json and camera_json (tables/ reads them
// through these too). Every key CameraJson and ShelfJson write is required:
// every dataset actsee has written carries them all (docs/dataset.md); each
// value must be of its kind, an integer within int's range, and in the range
// core::Camera::IsValid / core::Shelf::IsValid allow (the rules the YAML
// readers of configs/camera.yaml and shelf.yaml apply). `what` opens each
// message, so a caller can name the file and the attribute ("calib.h5:
// /@camera_json: missing 'fy'", "...: yaw_deg: expected a number", "...:
// position_cm: expected 3 numbers", "...: width_px: must be in 1..16384, got
// 0", "calib.h5: /@shelf_json: cells_x: expected an integer").
// @throws InputError as above.
core::Shelf ShelfFromJson(const std::string& text, const std::string& what = "shelf_json");
core::Camera CameraFromJson(const std::string& text, const std::string& what = "camera_json");

}  // namespace actsee::datagen
