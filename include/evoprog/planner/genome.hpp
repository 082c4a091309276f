#pragma once
// The 64-bit planner genome (paper section IV.A; ../shared/spec/genome.md).
// As a string, bit 0 is the first character; fields are read most-significant
// bit first. As an integer, string bit i is integer bit 63 - i, so the hex form
// 0x... reads in the same order as the string.
#include <cstdint>
#include <string>
#include <vector>

#include "evoprog/search/spec.hpp"

namespace evoprog {

/// One genome field: its token, first bit and width.
struct GenomeField {
  const char* token;
  int first_bit;
  int bits;
  const char* meaning;
};

/// The 32 fields in bit order (genome.md).
const std::vector<GenomeField>& genome_fields();

/// Genome fields held at fixed values (`evolve --fix FIELD=N`): a mask of
/// their bits and the bits' values.
struct FixedFields {
  std::uint64_t mask = 0, bits = 0;
  /// `g` with the fixed fields set to their values.
  std::uint64_t apply(std::uint64_t g) const { return (g & ~mask) | bits; }
  bool empty() const { return mask == 0; }
};
/// Parses "FIELD=N" items, FIELD a token of genome_fields() (e.g. "#I", "End_param")
/// and N a value number as `genome explain` prints it; throws ConfigError naming
/// the item, the field and the valid range. A field given twice keeps the last value.
FixedFields parse_fixed_fields(const std::vector<std::string>& items);
/// "#I=3, End=0" for the fields held by `f` (in genome order).
std::string fixed_fields_text(const FixedFields& f);

/// Every 64-bit value is a valid planner.
PlannerSpec decode(std::uint64_t genome);
/// The inverse of decode; throws ConfigError for a spec that uses a library
/// operator outside the genome (e.g. JADE's current-to-pbest).
std::uint64_t encode(const PlannerSpec& spec);
/// True when encode(spec) would succeed.
bool encodable(const PlannerSpec& spec);

/// 64 characters of 0/1, bit 0 first.
std::string genome_to_string(std::uint64_t genome);
/// "0x" followed by 16 hex digits.
std::string genome_to_hex(std::uint64_t genome);
/// Parses 64 characters of 0/1 or 0x + 1..16 hex digits; throws ConfigError
/// naming the text and what is wrong with it.
std::uint64_t parse_genome(const std::string& text);
/// True when `text` is written as a genome ("0x..." or 64 characters of 0/1)
/// rather than a planner's name; parse_genome says whether it is a valid one.
bool looks_like_genome(const std::string& text);

/// The value of field `f` in `genome`.
unsigned field_value(std::uint64_t genome, const GenomeField& f);

/// What each of the 2^bits values of field number `field` (index into
/// genome_fields()) means, in code order.
const std::vector<std::string>& genome_value_names(std::size_t field);

/// Every slot of a genome by name, one line per field ("bits 0-1  #CP = 2 ..."),
/// after the genome in hex and as a string: what `evoprog genome explain` prints.
std::string genome_explanation(std::uint64_t genome);

/// The genome reference page (docs/genome.md), generated from the tables above.
std::string genome_reference_markdown();

}  // namespace evoprog
