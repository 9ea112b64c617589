#include "hydrobem/io/model_switches.hpp"

#include "hydrobem/io/json_rules.hpp"

namespace hydrobem::io {

namespace {

const Names<HighInduction> high_induction_names = {
    {"buhl", HighInduction::buhl}, {"spera", HighInduction::spera}, {"none", HighInduction::none}};
const Names<ReynoldsBasis> reynolds_names = {{"undisturbed", ReynoldsBasis::undisturbed}, {"induced", ReynoldsBasis::induced}};
const Names<SkewModel> skew_names = {
    {"pitt-peters", SkewModel::pitt_peters}, {"glauert", SkewModel::glauert}, {"none", SkewModel::none}};

template <class T>
const char* name_of(Names<T> names, T v) {
  for (const auto& [name, value] : names)
    if (value == v) return name;
  return "";
}

}  // namespace

void read_model_switches(JsonObject& o, BemOptions& m) {
  m.tip_loss = o.boolean("tip_loss", false).value_or(m.tip_loss);
  m.hub_loss = o.boolean("hub_loss", false).value_or(m.hub_loss);
  if (const auto v = choice<HighInduction>(o, "high_induction", false, high_induction_names)) m.high_induction = *v;
  m.wake_rotation = o.boolean("wake_rotation", false).value_or(m.wake_rotation);
  m.drag_in_induction = o.boolean("drag_in_induction", false).value_or(m.drag_in_induction);
  if (const auto v = choice<ReynoldsBasis>(o, "reynolds", false, reynolds_names)) m.reynolds = *v;
  if (const auto v = choice<SkewModel>(o, "skew", false, skew_names)) m.skew = *v;
}

nlohmann::ordered_json model_switches_json(const BemOptions& m) {
  return {{"tip_loss", m.tip_loss},
          {"hub_loss", m.hub_loss},
          {"high_induction", name_of(high_induction_names, m.high_induction)},
          {"wake_rotation", m.wake_rotation},
          {"drag_in_induction", m.drag_in_induction},
          {"reynolds", name_of(reynolds_names, m.reynolds)},
          {"skew", name_of(skew_names, m.skew)}};
}

}  // namespace hydrobem::io
