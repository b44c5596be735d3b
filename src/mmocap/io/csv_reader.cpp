#include "mmocap/io/csv_reader.hpp"

#include <fast_float/fast_float.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "mmocap/core/error.hpp"
#include "mmocap/io/input_limits.hpp"

namespace mmocap {

namespace {

// The first read block; it doubles for a longer line, up to kMaxLineBytes. Small, so that a small file does not
// cost a zeroed megabyte (40 % of each fuzz input's time in the CSV harnesses, docs/RELIABILITY.md).
constexpr std::size_t kBlockSize = std::size_t{64} << 10;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  return "'" + out + "'";
}

// The row's fields as numbers in one pass, where each is a plain number or empty (NaN); false for anything else
// (spaces, a '+', text, another field count), which the general path then parses or refuses.
bool parse_plain_numbers(std::string_view line, std::span<double> values) {
  const char* p = line.data();
  const char* const end = p + line.size();
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (p == end || *p == ',') {
      values[c] = std::numeric_limits<double>::quiet_NaN();
    } else {
      const auto result = fast_float::from_chars(p, end, values[c]);
      if (result.ec != std::errc()) return false;
      p = result.ptr;
    }
    if (c + 1 == values.size()) return p == end;
    if (p == end || *p != ',') return false;
    ++p;
  }
  return false;
}

}  // namespace

CsvReader::CsvReader(std::string path, std::string comment_prefix, std::size_t header_rows)
    : path_(std::move(path)),
      comment_prefix_(comment_prefix.empty() ? std::string("#") : std::move(comment_prefix)),
      buffer_(kBlockSize) {
  open();
  std::string_view line;
  std::vector<std::string> first_row;
  while (read_line(line)) {
    if (line.starts_with(comment_prefix_)) {
      comments_.emplace_back(trim(line.substr(comment_prefix_.size())));
      continue;
    }
    if (trim(line).empty()) continue;
    split(line);
    if (header_rows == 2 && first_row.empty()) {
      for (const auto f : fields_) first_row.emplace_back(trim(f));
      continue;
    }
    if (header_rows == 2 && fields_.size() != first_row.size()) {
      fail("the second header line has " + std::to_string(fields_.size()) + " fields, the first " +
           std::to_string(first_row.size()));
    }
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      const std::string name = header_rows == 2 ? first_row[i] + "/" + std::string(trim(fields_[i]))
                                                : std::string(trim(fields_[i]));
      if (name.empty()) fail("empty column name in the header (column " + std::to_string(i + 1) + ")");
      for (std::size_t j = 0; j < header_.size(); ++j) {
        if (header_[j] == name) {
          fail("duplicate column '" + name + "' (columns " + std::to_string(j + 1) + " and " +
               std::to_string(i + 1) + ")");
        }
      }
      header_.push_back(name);
    }
    return;
  }
  fail_input(path_, 0,
             comments_.empty() && first_row.empty()
                 ? "empty file: expected a header line"
                 : (first_row.empty() ? "no header line after the comments" : "only one of the two header lines"));
}

CsvReader::CsvReader(std::string path, Lines) : path_(std::move(path)), buffer_(kBlockSize) { open(); }

void CsvReader::open() {
  file_.reset(std::fopen(path_.c_str(), "rb"));
  if (file_ == nullptr) fail_input(path_, 0, std::string("cannot open: ") + std::strerror(errno));
  std::error_code ec;
  file_bytes_ = static_cast<std::size_t>(std::filesystem::file_size(path_, ec));
  if (ec) file_bytes_ = 0;
}

CsvReader::~CsvReader() = default;

std::size_t CsvReader::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  return npos;
}

std::size_t CsvReader::require_column(std::string_view name) const {
  const std::size_t i = find_column(name);
  if (i == npos) fail_input(path_, 0, "missing column '" + std::string(name) + "' in the header");
  return i;
}

bool CsvReader::read_line(std::string_view& line) {
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const void* nl = std::memchr(start, '\n', end_ - begin_);
    if (nl != nullptr) {
      const char* stop = static_cast<const char*>(nl);
      line = std::string_view(start, static_cast<std::size_t>(stop - start));
      begin_ = static_cast<std::size_t>(stop - buffer_.data()) + 1;
      row_bytes_ = line.size() + 1;
      consumed_bytes_ += row_bytes_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_;
      return true;
    }
    if (eof_) {
      if (begin_ == end_) return false;
      line = std::string_view(start, end_ - begin_);
      begin_ = end_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      last_line_unterminated_ = true;
      ++line_;
      return true;
    }
    // Move the partial line to the front and read more; grow only for a line longer than the buffer.
    const std::size_t partial = end_ - begin_;
    if (begin_ > 0) std::memmove(buffer_.data(), start, partial);
    begin_ = 0;
    end_ = partial;
    if (end_ == buffer_.size()) {
      if (buffer_.size() >= kMaxLineBytes) {
        fail_input(path_, line_ + 1,
                   "a line longer than " + std::to_string(kMaxLineBytes) + " bytes (not a CSV file of this kind?)");
      }
      buffer_.resize(2 * buffer_.size());
    }
    const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_.get());
    if (got == 0) {
      if (std::ferror(file_.get())) fail_input(path_, line_, "read error");
      eof_ = true;
    }
    end_ += got;
  }
}

void CsvReader::split(std::string_view line) const {
  fields_split_ = true;
  fields_.clear();
  std::size_t pos = 0;
  for (;;) {
    const std::size_t comma = line.find(',', pos);
    if (comma == std::string_view::npos) {
      fields_.push_back(line.substr(pos));
      return;
    }
    fields_.push_back(line.substr(pos, comma - pos));
    pos = comma + 1;
  }
}

bool CsvReader::next_row() {
  std::string_view line;
  while (read_line(line)) {
    if (line.empty() || line.starts_with(comment_prefix_) || trim(line).empty()) continue;
    row_ = line;
    split(line);
    check_field_count();
    return true;
  }
  return false;
}

bool CsvReader::next_numbers(std::span<double> values) {
  if (values.size() != header_.size()) throw std::logic_error("CsvReader::next_numbers: one value per column");
  std::string_view line;
  while (read_line(line)) {
    if (line.empty() || line.starts_with(comment_prefix_)) continue;
    row_ = line;
    fields_split_ = false;
    if (parse_plain_numbers(line, values)) return true;
    if (trim(line).empty()) continue;
    split(line);
    check_field_count();
    for (std::size_t c = 0; c < values.size(); ++c) values[c] = number(c);
    return true;
  }
  return false;
}

void CsvReader::check_field_count() const {
  if (fields_.size() == header_.size()) return;
  std::string what = "expected " + std::to_string(header_.size()) + " fields as in the header, found " +
                     std::to_string(fields_.size());
  if (last_line_unterminated_ && fields_.size() < header_.size()) what += " (truncated last line)";
  fail(what);
}

std::size_t CsvReader::estimate_remaining_rows() const {
  if (row_bytes_ == 0 || file_bytes_ <= consumed_bytes_) return 0;
  return (file_bytes_ - consumed_bytes_) / row_bytes_ + 1;
}

std::string_view CsvReader::field(std::size_t column) const {
  if (!fields_split_) split(row_);
  return fields_[column];
}

double CsvReader::number(std::size_t column) const {
  std::string_view text = field(column);
  if (!text.empty() && (text.front() == ' ' || text.back() == ' ')) text = trim(text);
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  const char* first = text.data();
  const char* last = first + text.size();
  if (*first == '+') ++first;  // fast_float follows from_chars, which refuses a leading '+'
  const auto result = fast_float::from_chars(first, last, value);
  if (result.ec != std::errc() || result.ptr != last) {
    fail("column '" + header_[column] + "': expected a number, found " + quoted(fields_[column]));
  }
  return value;
}

double CsvReader::required_number(std::size_t column) const {
  const double v = number(column);
  if (std::isnan(v)) fail("column '" + header_[column] + "': expected a number, found an empty or NaN value");
  return v;
}

void CsvReader::fail(const std::string& what) const { fail_input(path_, line_, what); }

}  // namespace mmocap
