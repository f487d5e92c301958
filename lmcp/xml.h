// LMCP objects as XML (LMCPGuide section 7, the form AMASE scenario files use)
// and a small XML reader, enough for AMASE scenario files: elements,
// attributes, text, comments, processing instructions and the predefined and
// numeric character entities (no DTDs, no namespaces).
//
//   std::string xml;
//   AppendObjectXml(ToObject(state), 4, "Time=\"0\" ", &xml);
//   std::optional<XmlElement> root = ParseXml(xml, "scenario.xml", &error);
//   std::optional<Object> object = ObjectFromXml(root->children[0], "scenario.xml", nullptr,
//   &error);
#ifndef MTMR_LMCP_XML_H_
#define MTMR_LMCP_XML_H_

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lmcp/object.h"
#include "mtmr/error.h"

namespace mtmr {
namespace lmcp {

// Escapes &, <, >, " and ' for XML text and attribute values.
std::string XmlEscape(std::string_view text);

// Appends `object` (non-null) as an element <Type [attributes]Series="CMASI">
// with one child element per field, in wire order, indented by `indent`
// spaces, each line ending in '\n'.  `attributes` is inserted verbatim before
// Series (e.g. "Time=\"0\" ").  Null struct fields are left out (a reader
// then uses the default); reals are written in their shortest exact form.
void AppendObjectXml(const Object& object, int indent, const std::string& attributes,
                     std::string* out);

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;  // The element's character data, entities resolved.
  std::vector<XmlElement> children;
  int line = 0;  // Where the start tag begins (1-based).
  int column = 0;

  // The value of attribute `name`, or nullptr.
  const std::string* Attribute(std::string_view name) const;
  // The first child named `name`, or nullptr.
  const XmlElement* Child(std::string_view name) const;
};

// Parses a document with a single root element.  On malformed input returns
// nullopt with *error located at FILE:LINE:COL.
std::optional<XmlElement> ParseXml(std::string_view text, const std::string& file, Error* error);

// The object an LMCP XML element describes: the element's name is the CMASI
// type, child elements set fields (the others keep their defaults).  Child
// elements that name no field of the type (AMASE files carry some from
// older versions) are skipped and, if `skipped` is non-null, listed there as
// "Type.Name".  Bad values give nullopt and a located *error.
std::optional<Object> ObjectFromXml(const XmlElement& element, const std::string& file,
                                    std::vector<std::string>* skipped, Error* error);

}  // namespace lmcp
}  // namespace mtmr

#endif  // MTMR_LMCP_XML_H_
