// Private to libfdm: the columns of JSBSim's output groups, for the text (CSV, TABULAR) and
// SOCKET writers, with JSBSim 2020.3's labels, order and number formats.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fdm/model.hpp"
#include "fdm/output.hpp"

namespace fdm::internal {

struct ModelImpl;

// A named column read from one property (the per-item columns of the coefficients, fcs,
// ground_reactions and propulsion groups): `index` kNoProperty reads 0.
struct NamedColumn {
  std::string label;
  PropertyIndex index = kNoProperty;
  int precision = 6;   // significant digits, as JSBSim's default-formatted streams
  bool boolean = false;  // written as 1 or 0 (WOW)
  double scale = 1.0;
};

// What one directive writes, resolved against a model once.
struct ColumnLayout {
  std::uint32_t groups = 0;
  // aerosurfaces
  PropertyIndex da_cmd, de_cmd, dr_cmd, df_cmd, dal_deg, dar_deg, de_deg, dr_deg, df_deg;
  PropertyIndex dal_rad, dar_rad, de_rad, dr_rad, df_rad;
  std::vector<NamedColumn> coefficients, fcs, ground, propulsion;
  PropertyIndex total_gear[6];
  bool has_engines = false;
  // <property> columns
  std::vector<PropertyIndex> properties;
  std::vector<std::string> property_labels;         // text header: caption or /fdm/jsbsim/name
  std::vector<std::string> property_socket_labels;  // SOCKET header: caption or the name
};

// Resolves `directive` against `model` (warning, with file and line, about each property the
// model does not have: it is left out). `root_dir` is where engine files are looked for last.
ColumnLayout make_layout(const OutputDirective& directive, const Model& model);

// JSBSim's text header (without the line end), columns separated by `delimiter`.
std::string text_header(const ColumnLayout& layout, const std::string& delimiter);
// Appends one text record (without the line end).
void text_record(std::string& out, const ColumnLayout& layout, const Model& model, const std::string& delimiter);

// JSBSim's SOCKET label line ("<LABELS> ,Time,..."), without the line end.
std::string socket_header(const ColumnLayout& layout);
// Appends one SOCKET record (values in a 12-wide field with `precision` digits), without the
// line end.
void socket_record(std::string& out, const ColumnLayout& layout, const Model& model, int precision);

// Appends `v` as C++ streams write a double with `precision` significant digits (printf %g).
void append_number(std::string& out, double v, int precision, int width = 0);

}  // namespace fdm::internal
