#pragma once
// A blade as its file describes it: stations along the span and the airfoils they name.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hydrobem/core/error.hpp"
#include "hydrobem/polar/polar.hpp"
#include "hydrobem/polar/rotational.hpp"

namespace hydrobem {

struct Station {
  double r = 0.0;      // m from the rotor axis, along the blade
  double chord = 0.0;  // m
  double twist = 0.0;  // rad, positive reduces α (model.md §3)
  std::size_t airfoil = 0;  // index into Blade::airfoils
};

enum class Spacing { uniform, cosine };

// Analysis elements distinct from the stations (model.md §2): chord and twist interpolated, polars blended.
struct ElementSpec {
  int count = 40;
  Spacing spacing = Spacing::uniform;
};

// Which analysis elements a blade asks for: its stations, because the file says so ("elements":
// "stations") or because it says nothing, or interpolated elements by a spec.
struct Elements {
  enum class Source { stations_by_default, stations, spec };
  Source source = Source::stations_by_default;
  ElementSpec spec;  // used when source == spec

  Elements() = default;
  Elements(ElementSpec s) : source(Source::spec), spec(s) {}  // NOLINT: implicit, `blade.elements = ElementSpec{...}`
  static Elements stations() {
    Elements e;
    e.source = Source::stations;
    return e;
  }
  bool interpolated() const { return source == Source::spec; }
  bool stated() const { return source != Source::stations_by_default; }
};

struct Blade {
  int blades = 3;
  double tip_radius = 0.0;  // m
  double hub_radius = 0.0;  // m
  double precone = 0.0;     // rad
  double tilt = 0.0;        // rad
  std::vector<Station> stations;
  std::vector<Polar> airfoils;
  Elements elements;  // default: the stations are the elements, unstated
  // 3-D rotational augmentation applied to every element's polars with its own r/R and c/r (model.md §2).
  RotationalCorrection rotational_correction = RotationalCorrection::none;
  double rotational_tsr = 7.0;  // λ of the Du–Selig correction

  // How many analysis elements the solvers get (make_rotor): the spec's count, else one per station.
  std::size_t analysis_element_count() const {
    return elements.interpolated() ? static_cast<std::size_t>(elements.spec.count) : stations.size();
  }
};

// Every violated rule, each naming its field as a JSON pointer of the blade-file schema.
std::vector<Problem> validate(const Blade& blade);

}  // namespace hydrobem
