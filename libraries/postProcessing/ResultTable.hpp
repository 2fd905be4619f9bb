#pragma once
// The tables every post-processing utility writes: postProcessing/<utility>/<startTime>/<name>.dat
// (docs/formats.md). Format:
//
//   # <title line(s)>
//   # columns: time[s] delta_x[m] ...        one name[unit] per column, whitespace-separated
//   <row of numbers, 17 significant digits>
//
// A table is built in memory and written atomically (core::writeFileAtomically): a reader never
// sees half a table. An existing result is never replaced silently: see resultDirectory().
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/Case.hpp"

namespace softgrain::postProcessing {

struct Column {
    std::string name;
    std::string unit;   // "-" for a dimensionless value
};

class ResultTable {
public:
    ResultTable(std::vector<std::string> comments, std::vector<Column> columns);

    // Throws std::invalid_argument when the row's length differs from the column count.
    void addRow(std::span<const double> values);
    std::size_t rowCount() const { return rows_.size(); }
    const std::vector<Column>& columns() const { return columns_; }

    std::string text() const;
    void write(const std::filesystem::path& file) const;

private:
    std::vector<std::string> comments_;
    std::vector<Column> columns_;
    std::vector<std::vector<double>> rows_;
};

// postProcessing/<utility>/<startTime>/ of a case. When `overwrite` is false and any of the
// named files already exists there, throws core::InputError naming that file and the -overwrite
// option: results are never replaced silently.
std::filesystem::path resultDirectory(const core::Case& theCase, const std::string& utility, const std::string& startTime,
                                      std::span<const std::string> fileNames, bool overwrite);

// Reads a table written by ResultTable (used by plotCase and the tests): checks that the columns
// line is present and that every row has one finite number per column. Throws core::InputError
// naming file:line.
struct ParsedTable {
    std::vector<Column> columns;
    std::vector<std::vector<double>> rows;
    // Index of a column by name; throws core::InputError when absent.
    std::size_t column(const std::string& name, const std::filesystem::path& file) const;
};
ParsedTable readTable(const std::filesystem::path& file);

// "%.17g": enough digits that a number reads back exactly.
std::string formatNumber(double value);

} // namespace softgrain::postProcessing
