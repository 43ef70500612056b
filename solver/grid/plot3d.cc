#include "solver/grid/plot3d.h"

#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "absl/strings/str_format.h"
#include "solver/grid/output_file.h"
#include "solver/status/status_macros.h"

namespace dynderiv::grid {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the binary Plot3D writer assumes a little-endian host");

constexpr int kMaxBlocks = 100000;

// ---------------------------------------------------------------- writing

absl::Status WriteAscii(const std::vector<StructuredBlock>& blocks,
                        std::FILE* f) {
  std::fprintf(f, "%zu\n", blocks.size());
  for (const StructuredBlock& b : blocks) {
    std::fprintf(f, "%d %d %d\n", b.ni(), b.nj(), b.nk());
  }
  for (const StructuredBlock& b : blocks) {
    for (const std::vector<double>* c : {&b.x(), &b.y(), &b.z()}) {
      for (size_t n = 0; n < c->size(); ++n) {
        std::fprintf(f, "%.17g%c", (*c)[n], n % 4 == 3 ? '\n' : ' ');
      }
      std::fputc('\n', f);
    }
  }
  return absl::OkStatus();
}

void WriteRecord(std::FILE* f, const void* data, uint64_t bytes) {
  const auto marker = static_cast<uint32_t>(bytes);
  std::fwrite(&marker, sizeof marker, 1, f);
  std::fwrite(data, 1, bytes, f);
  std::fwrite(&marker, sizeof marker, 1, f);
}

absl::Status WriteBinary(const std::vector<StructuredBlock>& blocks,
                         std::FILE* f) {
  const auto count = static_cast<int32_t>(blocks.size());
  WriteRecord(f, &count, sizeof count);
  std::vector<int32_t> dims;
  for (const StructuredBlock& b : blocks) {
    dims.insert(dims.end(), {b.ni(), b.nj(), b.nk()});
  }
  WriteRecord(f, dims.data(), dims.size() * sizeof(int32_t));
  for (const StructuredBlock& b : blocks) {
    const uint64_t bytes = 3 * uint64_t(b.PointCount()) * sizeof(double);
    if (bytes > UINT32_MAX) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "a block of %d points exceeds the 4 GiB Fortran record limit",
          b.PointCount()));
    }
    const auto marker = static_cast<uint32_t>(bytes);
    std::fwrite(&marker, sizeof marker, 1, f);
    for (const std::vector<double>* c : {&b.x(), &b.y(), &b.z()}) {
      std::fwrite(c->data(), sizeof(double), c->size(), f);
    }
    std::fwrite(&marker, sizeof marker, 1, f);
  }
  return absl::OkStatus();
}

// ---------------------------------------------------------------- reading

// Checks the header against the limits and allocates the blocks.
absl::StatusOr<std::vector<StructuredBlock>> AllocateBlocks(
    const std::string& path, int64_t count, const std::vector<int64_t>& dims,
    int64_t max_points) {
  int64_t points = 0;
  std::vector<StructuredBlock> blocks;
  for (int64_t b = 0; b < count; ++b) {
    const int64_t ni = dims[3 * b], nj = dims[3 * b + 1], nk = dims[3 * b + 2];
    if (ni < 2 || nj < 2 || nk < 2 || ni > INT32_MAX || nj > INT32_MAX ||
        nk > INT32_MAX) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: block %d has dimensions %d x %d x %d; each must be >= 2 (a 3-D "
          "grid)",
          path, b, ni, nj, nk));
    }
    // Each dimension fits 31 bits, so ni·nj cannot overflow; ni·nj·nk can.
    const int64_t plane = ni * nj;
    if (plane > max_points - points || nk > (max_points - points) / plane) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: the grid has more than the configured maximum of %d points "
          "(at block %d)",
          path, max_points, b));
    }
    points += plane * nk;
  }
  for (int64_t b = 0; b < count; ++b) {
    blocks.emplace_back(int(dims[3 * b]), int(dims[3 * b + 1]),
                        int(dims[3 * b + 2]));
  }
  return blocks;
}

absl::Status CheckFinite(const std::string& path,
                         const std::vector<StructuredBlock>& blocks) {
  for (size_t b = 0; b < blocks.size(); ++b) {
    const char* names[3] = {"x", "y", "z"};
    int axis = 0;
    for (const std::vector<double>* c :
         {&blocks[b].x(), &blocks[b].y(), &blocks[b].z()}) {
      for (size_t n = 0; n < c->size(); ++n) {
        if (!std::isfinite((*c)[n])) {
          return absl::InvalidArgumentError(
              absl::StrFormat("%s: block %d point %d has %s = %g (not finite)",
                              path, b, n, names[axis], (*c)[n]));
        }
      }
      ++axis;
    }
  }
  return absl::OkStatus();
}

class AsciiReader {
 public:
  AsciiReader(const std::string& path, const std::string& text)
      : path_(path), p_(text.data()), end_(text.data() + text.size()) {}

  absl::StatusOr<std::vector<StructuredBlock>> Read(int64_t max_points) {
    int64_t count = 0;
    RETURN_IF_ERROR(Integer("the block count", &count));
    if (count < 1 || count > kMaxBlocks) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: block count %d is outside [1, %d]", path_, count, kMaxBlocks));
    }
    std::vector<int64_t> dims(3 * count);
    for (int64_t n = 0; n < 3 * count; ++n) {
      RETURN_IF_ERROR(Integer("a block dimension", &dims[n]));
    }
    ASSIGN_OR_RETURN(auto blocks,
                     AllocateBlocks(path_, count, dims, max_points));
    for (size_t b = 0; b < blocks.size(); ++b) {
      for (std::vector<double>* c :
           {&(blocks)[b].x(), &(blocks)[b].y(), &(blocks)[b].z()}) {
        for (double& v : *c) {
          RETURN_IF_ERROR(Real(b, &v));
        }
      }
    }
    SkipSpace();
    if (p_ != end_) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: unexpected data after the last block's coordinates (an "
          "iblanked or function file?)",
          path_));
    }
    return blocks;
  }

 private:
  void SkipSpace() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\t' ||
                          *p_ == '\r' || *p_ == ',')) {
      ++p_;
    }
  }
  absl::Status Integer(const char* what, int64_t* value) {
    SkipSpace();
    const auto [next, ec] = std::from_chars(p_, end_, *value);
    if (ec != std::errc() || (next != end_ && *next == '.')) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: expected an integer for %s at byte %d", path_, what, Offset()));
    }
    p_ = next;
    return absl::OkStatus();
  }
  absl::Status Real(size_t block, double* value) {
    SkipSpace();
    if (p_ == end_) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: the file ends inside block %d's coordinates (truncated?)", path_,
          block));
    }
    const auto [next, ec] = std::from_chars(p_, end_, *value);
    if (ec != std::errc()) {
      return absl::InvalidArgumentError(
          absl::StrFormat("%s: expected a number in block %d at byte %d", path_,
                          block, Offset()));
    }
    p_ = next;
    return absl::OkStatus();
  }
  int64_t Offset() const { return p_ - begin_; }

  const std::string& path_;
  const char* p_;
  const char* end_;
  const char* begin_ = p_;
};

class BinaryReader {
 public:
  BinaryReader(const std::string& path, const std::string& bytes)
      : path_(path), bytes_(bytes) {}

  absl::StatusOr<std::vector<StructuredBlock>> Read(int64_t max_points) {
    int32_t count = 0;
    RETURN_IF_ERROR(Record("the block-count record", &count, sizeof count));
    if (count < 1 || count > kMaxBlocks) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: block count %d is outside [1, %d]", path_, count, kMaxBlocks));
    }
    std::vector<int32_t> raw(3 * size_t(count));
    RETURN_IF_ERROR(Record("the dimensions record", raw.data(),
                           raw.size() * sizeof(int32_t)));
    const std::vector<int64_t> dims(raw.begin(), raw.end());
    ASSIGN_OR_RETURN(auto blocks,
                     AllocateBlocks(path_, count, dims, max_points));
    for (size_t b = 0; b < blocks.size(); ++b) {
      StructuredBlock& block = (blocks)[b];
      const uint64_t n = uint64_t(block.PointCount());
      uint32_t marker = 0;
      if (!Take(&marker, sizeof marker)) return Truncated(b);
      if (marker == 3 * n * sizeof(float)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s: block %d is in single precision; dynderiv reads double "
            "precision Plot3D files",
            path_, b));
      }
      if (marker == 3 * n * sizeof(double) + n * sizeof(int32_t)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s: block %d carries iblank values; write the grid without "
            "iblanking",
            path_, b));
      }
      if (marker != 3 * n * sizeof(double)) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s: block %d's record holds %d bytes, but %d x %d x %d points "
            "need %d",
            path_, b, marker, block.ni(), block.nj(), block.nk(),
            3 * n * sizeof(double)));
      }
      for (std::vector<double>* c : {&block.x(), &block.y(), &block.z()}) {
        if (!Take(c->data(), n * sizeof(double))) return Truncated(b);
      }
      uint32_t closing = 0;
      if (!Take(&closing, sizeof closing) || closing != marker) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s: block %d's record has no matching closing marker", path_, b));
      }
    }
    if (offset_ != bytes_.size()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: %d bytes of unexpected data after the last block", path_,
          bytes_.size() - offset_));
    }
    return blocks;
  }

 private:
  bool Take(void* out, uint64_t n) {
    if (bytes_.size() - offset_ < n) return false;
    std::memcpy(out, bytes_.data() + offset_, n);
    offset_ += n;
    return true;
  }
  absl::Status Truncated(size_t block) const {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: the file ends inside block %d (truncated?)", path_, block));
  }
  absl::Status Record(const char* what, void* out, uint32_t bytes) {
    uint32_t open = 0, close = 0;
    if (!Take(&open, sizeof open) || open != bytes || !Take(out, bytes) ||
        !Take(&close, sizeof close) || close != bytes) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: %s is not a %d-byte Fortran record (not a multi-block, 3-D, "
          "little-endian Plot3D grid?)",
          path_, what, bytes));
    }
    return absl::OkStatus();
  }

  const std::string& path_;
  const std::string& bytes_;
  size_t offset_ = 0;
};

}  // namespace

absl::Status WritePlot3d(const std::vector<StructuredBlock>& blocks,
                         const std::string& path, Plot3dFormat format) {
  ASSIGN_OR_RETURN(auto file,
                   OpenForWriting(path, format == Plot3dFormat::kBinary));
  absl::Status s = format == Plot3dFormat::kAscii
                       ? WriteAscii(blocks, file.get())
                       : WriteBinary(blocks, file.get());
  if (!s.ok()) return s;
  return CloseChecked(std::move(file), path);
}

absl::StatusOr<std::vector<StructuredBlock>> ReadPlot3d(const std::string& path,
                                                        int64_t max_points) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::NotFoundError(
        absl::StrFormat("%s: cannot open: %s", path, std::strerror(errno)));
  }
  const std::string bytes{std::istreambuf_iterator<char>(in),
                          std::istreambuf_iterator<char>()};
  if (bytes.empty()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: the file is empty", path));
  }
  // A binary file starts with the 4-byte marker of a 4-byte record; text
  // starts with a digit or white space.
  uint32_t first = 0;
  if (bytes.size() >= 4) std::memcpy(&first, bytes.data(), 4);
  absl::StatusOr<std::vector<StructuredBlock>> blocks =
      first == 4 ? BinaryReader(path, bytes).Read(max_points)
                 : AsciiReader(path, bytes).Read(max_points);
  if (!blocks.ok()) return blocks.status();
  RETURN_IF_ERROR(CheckFinite(path, *blocks));
  return blocks;
}

}  // namespace dynderiv::grid
