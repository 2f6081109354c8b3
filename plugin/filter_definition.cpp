// The MeshLab filters' names, descriptions, parameter lists and scripts. See the header.
#include "filter_definition.h"

#include <featurelines/errors.h>

namespace featurelines::meshlab {
namespace {

// Attribute text of an XML file: the five characters XML reserves, escaped.
std::string xml_attribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* meshlab_type(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::integer: return "RichInt";
    case ParameterKind::real: return "RichFloat";
    case ParameterKind::boolean: return "RichBool";
    case ParameterKind::choice: return "RichEnum";
  }
  return "";
}

}  // namespace

const char* filter_name(FilterVariant variant) {
  return variant == FilterVariant::basic ? "Extract Feature Lines from Point Cloud"
                                         : "Extract Feature Lines from Point Cloud (all parameters)";
}

const char* filter_info(FilterVariant variant) {
  // The dialog shows this text above the parameters; every parameter has a tooltip.
  if (variant == FilterVariant::basic)
    return "Closed sharp feature lines of the current layer's points (Demarsin et al. 2005, "
           "with steps of our own): a new layer <i>Feature lines</i> of vertices and edges; "
           "Tables 1 and 2 of the paper go to the log. The other parameters are in "
           "<i>Extract Feature Lines from Point Cloud (all parameters)</i>.";
  // One line: with 19 parameters, every line of text above them counts on a 768-pixel screen.
  return "<i>Extract Feature Lines from Point Cloud</i> with every parameter; hover one for "
         "what it does.";
}

const char* line_layer_name() { return "Feature lines"; }

std::vector<const ParameterDescriptor*> filter_parameters(FilterVariant variant) {
  std::vector<const ParameterDescriptor*> out;
  for (const ParameterDescriptor& d : parameter_table())
    if (variant == FilterVariant::all_parameters || d.group == ParameterGroup::basic)
      out.push_back(&d);
  return out;
}

bool paper_preset_sets(const ParameterDescriptor& d) {
  return d.get(paper_parameters()) != d.get(Parameters{});
}

Parameters filter_run_parameters(FilterVariant variant, bool paper_method,
                                 const std::vector<double>& values) {
  const std::vector<const ParameterDescriptor*> shown = filter_parameters(variant);
  if (values.size() != shown.size())
    throw InvalidInput("the filter has " + std::to_string(shown.size()) + " parameters, got " +
                       std::to_string(values.size()) + " values");
  Parameters p = paper_method ? paper_parameters() : Parameters{};
  for (std::size_t i = 0; i < shown.size(); ++i) {
    check_parameter_value(*shown[i], values[i], "'" + std::string(shown[i]->label) + "'");
    if (!(paper_method && paper_preset_sets(*shown[i]))) shown[i]->set(p, values[i]);
  }
  return p;
}

std::string filter_script(FilterVariant variant, bool paper_method) {
  const Parameters defaults;
  std::string text = "<!DOCTYPE FilterScript>\n<FilterScript>\n <filter name=\"" +
                     xml_attribute(filter_name(variant)) + "\">\n";
  for (const ParameterDescriptor* d : filter_parameters(variant)) {
    const double value = d->get(defaults);
    text += "  <Param name=\"" + xml_attribute(d->meshlab_name) + "\" type=\"" +
            meshlab_type(d->kind) + "\" value=\"";
    if (d->kind == ParameterKind::choice) {
      text += std::to_string(static_cast<int>(value)) + "\" enum_cardinality=\"" +
              std::to_string(d->choices.size()) + "\"";
      for (std::size_t i = 0; i < d->choices.size(); ++i)
        text += " enum_val" + std::to_string(i) + "=\"" + xml_attribute(d->choices[i].label) + "\"";
    } else {
      text += xml_attribute(format_parameter_value(*d, value)) + "\"";
    }
    text += " description=\"" + xml_attribute(d->label) + "\" tooltip=\"" +
            xml_attribute(d->tooltip) + "\"/>\n";
  }
  text += std::string("  <Param name=\"") + ColorBySegmentParameter::name +
          "\" type=\"RichBool\" value=\"" +
          (ColorBySegmentParameter::default_value ? "true" : "false") + "\" description=\"" +
          xml_attribute(ColorBySegmentParameter::label) + "\" tooltip=\"" +
          xml_attribute(ColorBySegmentParameter::tooltip) + "\"/>\n";
  text += std::string("  <Param name=\"") + PaperMethodParameter::name +
          "\" type=\"RichBool\" value=\"" + (paper_method ? "true" : "false") +
          "\" description=\"" + xml_attribute(PaperMethodParameter::label) + "\" tooltip=\"" +
          xml_attribute(PaperMethodParameter::tooltip) + "\"/>\n";
  return text + " </filter>\n</FilterScript>\n";
}

}  // namespace featurelines::meshlab
