#pragma once
// The spec reference (docs/spec_reference.md), generated from the loader itself: every field the
// scene loader reads, with the type, range and default its getter checks (scene/json_object.h
// FieldLog), the unit and meaning from the field descriptions (scene/field_docs.h), and which
// backend uses or ignores it (each backend's own field classification). A test fails when the
// committed page differs from what `shaker spec-reference` prints.

#include <string>

namespace shaker {

/// The whole page as Markdown. Throws std::logic_error naming the fields the loader reads that have
/// no description, and the descriptions of fields it no longer reads.
std::string spec_reference_markdown();

}  // namespace shaker
