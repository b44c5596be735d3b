#pragma once
// A streaming reader for the project's CSV files (docs/FORMATS.md): '#' comment lines, one header line, then
// comma-separated rows. The file is read in fixed-size blocks, so a recording of any length is never held in
// memory as text. CRLF line endings are accepted. Numbers are parsed with fast_float.
//
// Fields of the current row are views into the reader's buffer, valid until the next call to next_row().

#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mmocap {

class CsvReader {
 public:
  // Opens the file and reads comments and the header. Throws InputError when the file cannot be opened, is
  // empty, or has no header line. Lines that start with `comment_prefix` (non-empty) are comments: "#" in the
  // project's files, "//" in vendor exports (Xsens MT Manager, the gait toolbox's Vicon and IMU CSVs).
  //
  // header_rows 2 (gaitmap's CSVs: sensor, then axis): the first two lines after the comments are the header,
  // and a column is named "<first>/<second>" ("left_sensor/acc_x"); an empty first-row name is allowed there.
  explicit CsvReader(std::string path, std::string comment_prefix = "#", std::size_t header_rows = 1);
  // Opens the file for next_line() alone (no comments, no header): the same bounded line reading for a text
  // format that is not comma-separated (OpenSim's tables, io/opensim.hpp).
  struct Lines {};
  CsvReader(std::string path, Lines);
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::string>& comments() const { return comments_; }  // without the leading '#'

  // Index of a header column; throws InputError naming the file and the column when it is missing.
  std::size_t require_column(std::string_view name) const;
  // Index of a header column, or npos.
  std::size_t find_column(std::string_view name) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // Advances to the next data row; false at the end of the file. Comment and blank lines are skipped. Throws
  // InputError when the row's field count differs from the header's (naming a truncated last line as such).
  bool next_row();
  // next_row() and number() of every column at once (values holds header().size()), in one pass over the row
  // where every field is a plain number or empty (the recordings' rows): the same values and the same errors.
  // field() still gives the row's text.
  bool next_numbers(std::span<double> values);

  std::size_t line() const { return line_; }  // 1-based line number of the current row
  // Rows still to come, guessed from the file's size and the current row's length (for reserving memory).
  std::size_t estimate_remaining_rows() const;
  std::string_view field(std::size_t column) const;
  // The field as a number: an empty field or "nan" is NaN; anything else that is not a number is an error
  // naming the file, line and column.
  double number(std::size_t column) const;
  // Same, but a missing value is an error too (for time stamps and labels that must be there).
  double required_number(std::size_t column) const;

  [[noreturn]] void fail(const std::string& what) const;  // InputError at the current line

  // The next line as it is (without its line end; line() is its number); false at the end of the file. A line
  // longer than kMaxLineBytes (io/input_limits.hpp) is an InputError naming the file and the line.
  bool next_line(std::string_view& line) { return read_line(line); }

 private:
  void open();                             // the file, and its size
  bool read_line(std::string_view& line);  // false at end of file
  void split(std::string_view line) const;
  void check_field_count() const;

  std::string path_;
  std::string comment_prefix_;
  // Owned by a member, not closed in the destructor: a constructor that throws (a bad header) runs no destructor,
  // and every refused file leaked its descriptor until fuzz_trajectory_csv ran out of them.
  struct CloseFile {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, CloseFile> file_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;  // start of unread data in buffer_
  std::size_t end_ = 0;    // end of valid data in buffer_
  bool eof_ = false;
  bool last_line_unterminated_ = false;
  std::size_t line_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string> comments_;
  // The current row's fields, split when asked for (next_numbers() does not need them).
  std::string_view row_;
  mutable std::vector<std::string_view> fields_;
  mutable bool fields_split_ = false;
  std::size_t row_bytes_ = 0;
  std::size_t file_bytes_ = 0;
  std::size_t consumed_bytes_ = 0;
};

}  // namespace mmocap
