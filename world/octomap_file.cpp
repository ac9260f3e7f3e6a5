#include "world/octomap_file.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "base/text_file.hpp"

namespace lf::world {
namespace {

// OctoMap's own readers (OcTree::readBinary, AbstractOcTree::read) print progress and errors to
// stderr, which would break lf-plan's one-line error contract, and recurse without a depth limit
// on corrupt data. So the header is parsed here and the node structure is checked first; only
// then does OctoMap read the (now known good) node data, through calls that print nothing.

constexpr std::string_view kBinaryHeader = "# Octomap OcTree binary file";  // .bt
constexpr std::string_view kFullHeader = "# Octomap OcTree file";           // .ot
constexpr int kTreeDepth = 16;  // fixed in OctoMap; no valid file nests deeper

struct MapHeader {
  std::string tree_type;
  std::size_t node_count = 0;
  double resolution = 0;
  std::size_t data_offset = 0;  // first byte after the "data" line
};

class MapFile {
 public:
  MapFile(std::string contents, std::string shown_name)
      : contents_(std::move(contents)), shown_name_(std::move(shown_name)) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw MapFileError("cannot read '" + shown_name_ + "' (" + problem + ")");
  }
  const std::string& contents() const { return contents_; }
  const std::string& shown_name() const { return shown_name_; }

 private:
  std::string contents_;
  std::string shown_name_;
};

std::string lowercase_extension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// The header both formats share: a first line, then "id", "size", "res" and "data" lines in any
// order, '#' comment lines and unknown keywords skipped (as OctoMap does).
MapHeader parse_header(const MapFile& file, std::string_view first_line, const char* format) {
  if (!std::string_view(file.contents()).starts_with(first_line)) {
    throw MapFileError("'" + file.shown_name() + "' is not an OctoMap " + format + " file");
  }
  std::istringstream stream(file.contents());
  std::string line;
  std::getline(stream, line);
  MapHeader header;
  bool has_data = false, has_id = false, has_res = false;
  for (std::string token; !has_data && stream >> token;) {
    if (token == "id") {
      has_id = static_cast<bool>(stream >> header.tree_type);
    } else if (token == "size") {
      stream >> header.node_count;
    } else if (token == "res") {
      has_res = static_cast<bool>(stream >> header.resolution);
    } else {
      has_data = token == "data";  // comments, "data" and unknown keywords end at the newline
    }
    if (!stream) file.fail("malformed header");
    if (token != "id" && token != "size" && token != "res") std::getline(stream, line);
  }
  if (!has_data || !has_id || !has_res) file.fail("header lacks id, res or data");
  if (!(std::isfinite(header.resolution) && header.resolution > 0)) {
    file.fail("resolution must be positive");
  }
  if (header.tree_type != "OcTree") {
    throw MapFileError("'" + file.shown_name() + "' holds a " + header.tree_type +
                       ", not an OcTree");
  }
  header.data_offset = stream.eof() ? file.contents().size() : std::size_t(stream.tellg());
  return header;
}

// Walks the structure of .bt node data: each inner node is two bytes of 2-bit child codes,
// code 3 meaning "has children", whose bytes follow depth-first.
bool binary_nodes_ok(const std::string& data, std::size_t& offset, int depth) {
  if (offset + 2 > data.size()) return false;
  const auto first = static_cast<unsigned char>(data[offset]);
  const auto second = static_cast<unsigned char>(data[offset + 1]);
  offset += 2;
  for (int child = 0; child < 8; ++child) {
    const unsigned bits = child < 4 ? first : second;
    const unsigned code = (bits >> ((child % 4) * 2)) & 3u;
    if (code != 3u) continue;
    if (depth + 1 >= kTreeDepth || !binary_nodes_ok(data, offset, depth + 1)) return false;
  }
  return true;
}

// Walks the structure of .ot node data: each node is its float value and a byte of child flags.
bool full_nodes_ok(const std::string& data, std::size_t& offset, int depth) {
  constexpr std::size_t kNodeBytes = sizeof(float) + 1;
  if (offset + kNodeBytes > data.size()) return false;
  const auto children = static_cast<unsigned char>(data[offset + sizeof(float)]);
  offset += kNodeBytes;
  if (children != 0 && depth >= kTreeDepth) return false;
  for (int child = 0; child < 8; ++child) {
    if ((children >> child & 1u) && !full_nodes_ok(data, offset, depth + 1)) return false;
  }
  return true;
}

std::shared_ptr<const octomap::OcTree> read_tree(const MapFile& file, bool binary) {
  const MapHeader header =
      parse_header(file, binary ? kBinaryHeader : kFullHeader, binary ? "binary (.bt)" : "(.ot)");
  auto tree = std::make_shared<octomap::OcTree>(header.resolution);
  if (header.node_count == 0) return tree;
  std::size_t end = header.data_offset;
  const bool structure_ok =
      binary ? binary_nodes_ok(file.contents(), end, 0) : full_nodes_ok(file.contents(), end, 0);
  if (!structure_ok) file.fail("truncated or corrupt node data");
  std::istringstream data(file.contents().substr(header.data_offset, end - header.data_offset));
  if (binary) {
    tree->readBinaryData(data);
  } else {
    tree->readData(data);
  }
  if (tree->size() != header.node_count) {
    file.fail("holds " + std::to_string(tree->size()) + " nodes, its header says " +
              std::to_string(header.node_count));
  }
  return tree;
}

}  // namespace

std::shared_ptr<const octomap::OcTree> read_octomap_file(const std::filesystem::path& file,
                                                         const std::string& shown_name) {
  const std::string extension = lowercase_extension(file);
  if (extension != ".bt" && extension != ".ot") {
    throw MapFileError("unsupported map file '" + shown_name + "' (expected a .bt or .ot file)");
  }
  std::string contents;
  try {
    contents = base::read_text_file(file, shown_name);
  } catch (const base::FileReadError& error) {
    throw MapFileError(error.what());
  }
  return parse_octomap(std::move(contents),
                       extension == ".bt" ? MapFormat::binary : MapFormat::full, shown_name);
}

std::shared_ptr<const octomap::OcTree> parse_octomap(std::string contents, MapFormat format,
                                                     const std::string& shown_name) {
  const MapFile map_file(std::move(contents), shown_name);
  try {
    return read_tree(map_file, format == MapFormat::binary);
  } catch (const MapFileError&) {
    throw;
  } catch (const std::exception& error) {  // e.g. bad_alloc
    map_file.fail(error.what());
  }
}

}  // namespace lf::world
