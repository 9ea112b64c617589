#pragma once
// The steady model's switches as files write them (model.md §3, §6): a blade file's "model" block, a study's
// "model" and a case file's top-level keys. One reader and one writer, so the three say the same thing.
#include <nlohmann/json.hpp>

#include "hydrobem/bem/options.hpp"
#include "hydrobem/io/json_object.hpp"

namespace hydrobem::io {

// tip_loss, hub_loss, high_induction, wake_rotation, drag_in_induction, reynolds, skew: each one present
// replaces its value in `m`, the others are left as they are (the caller's defaults). Problems go to `o`'s list.
void read_model_switches(JsonObject& o, BemOptions& m);

// All seven switches of `m`, in the keys read_model_switches reads.
nlohmann::ordered_json model_switches_json(const BemOptions& m);

}  // namespace hydrobem::io
