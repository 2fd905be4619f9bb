#include "postProcessing/ResultTable.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/InputError.hpp"

namespace softgrain::postProcessing {

std::string formatNumber(double value)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

ResultTable::ResultTable(std::vector<std::string> comments, std::vector<Column> columns)
    : comments_(std::move(comments)), columns_(std::move(columns))
{
}

void ResultTable::addRow(std::span<const double> values)
{
    if (values.size() != columns_.size())
        throw std::invalid_argument("ResultTable: a row of " + std::to_string(values.size()) + " values for " +
                                    std::to_string(columns_.size()) + " columns");
    rows_.emplace_back(values.begin(), values.end());
}

std::string ResultTable::text() const
{
    std::string out;
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    for (const auto& line : comments_) out.append("# ").append(line).append("\n");
    out += "# columns:";
    for (const auto& c : columns_) out.append(" ").append(c.name).append("[").append(c.unit).append("]");
    out += '\n';
    for (const auto& row : rows_) {
        for (std::size_t k = 0; k < row.size(); ++k) out.append(k ? " " : "").append(formatNumber(row[k]));
        out += '\n';
    }
    return out;
}

void ResultTable::write(const std::filesystem::path& file) const
{
    std::filesystem::create_directories(file.parent_path());
    core::writeFileAtomically(file, text());
}

std::filesystem::path resultDirectory(const core::Case& theCase, const std::string& utility, const std::string& startTime,
                                      std::span<const std::string> fileNames, bool overwrite)
{
    const auto directory = theCase.root() / "postProcessing" / utility / startTime;
    if (!overwrite)
        for (const auto& name : fileNames)
            if (std::filesystem::exists(directory / name))
                throw core::InputError({(directory / name).string(), 0}, "-overwrite",
                                       "this result exists already; give -overwrite to replace it (or move it away)");
    return directory;
}

std::size_t ParsedTable::column(const std::string& name, const std::filesystem::path& file) const
{
    for (std::size_t k = 0; k < columns.size(); ++k)
        if (columns[k].name == name) return k;
    throw core::InputError({file.string(), 0}, name, "no such column in the table's '# columns:' header");
}

ParsedTable readTable(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in) throw core::InputError({file.string(), 0}, "", "cannot open the table");
    ParsedTable table;
    bool haveColumns = false;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.empty()) continue;
        if (line[0] == '#') {
            const std::string tag = "# columns:";
            if (line.compare(0, tag.size(), tag) != 0) continue;
            std::istringstream words(line.substr(tag.size()));
            std::string word;
            while (words >> word) {
                const auto open = word.find('['), close = word.rfind(']');
                if (open == std::string::npos || close != word.size() - 1 || open == 0)
                    throw core::InputError({file.string(), lineNumber}, "", "column '" + word + "' is not written name[unit]");
                table.columns.push_back({word.substr(0, open), word.substr(open + 1, close - open - 1)});
            }
            haveColumns = true;
            continue;
        }
        if (!haveColumns) throw core::InputError({file.string(), lineNumber}, "", "a data row before the '# columns:' header");
        std::istringstream items(line);
        std::vector<double> row;
        double v;
        while (items >> v) row.push_back(v);
        if (!items.eof() || row.size() != table.columns.size())
            throw core::InputError({file.string(), lineNumber}, "", "expected " + std::to_string(table.columns.size()) + " numbers");
        for (double x : row)
            if (!std::isfinite(x)) throw core::InputError({file.string(), lineNumber}, "", "a value is not finite");
        table.rows.push_back(std::move(row));
    }
    if (!haveColumns) throw core::InputError({file.string(), 0}, "", "no '# columns:' header");
    return table;
}

} // namespace softgrain::postProcessing
