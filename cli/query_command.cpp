// `hxtube query FILE`: filter, select, sort and print a table of a sweep's results file or of a
// run file. Expressions are parsed by muparser; "and"/"or" are accepted for "&&"/"||".
#include <algorithm>
#include <cstring>
#include <deque>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <memory>
#include <muParser.h>
#include <numeric>
#include <regex>
#include <sstream>

#include "commands.hpp"
#include "config_reader.hpp"
#include "storage/results_file.hpp"
#include "storage/run_file_tables.hpp"

namespace hxtube {

namespace {

struct QueryArgs {
    std::string file, table, where, select, sort, format = "table";
    bool describe = false, units = false;
    long limit = -1;
};

// A table and how many of its columns are its own: a sweep's extra table is followed by the
// /points columns it lacks (by point_id), which --where, --select and --sort may name.
struct QueryTable {
    Table t;
    std::size_t own = 0;
    bool run_file = false;  // written by hxtube run (its tables: run_file_tables)
};

std::vector<std::string> split_list(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, ',');) {
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

std::string names_of(const Table& t, bool numeric_only = false) {
    std::string s;
    for (std::size_t c = 0; c < t.columns.size(); ++c)
        if (!numeric_only || !t.is_string(c)) s += (s.empty() ? "" : ", ") + t.columns[c].name;
    return s;
}

// A comparison of a string column with a quoted text, turned into a 0/1 variable per row.
struct StringTest {
    std::size_t column;
    std::string text;
    double value = 0;
};

// The --where text in muparser's syntax: and/or/not in any case to &&, ||, !; a lone "=" (an
// assignment in muparser, which would select every row) refused; `col == "text"` and
// `col != "text"` on string columns to variables in `tests`.
std::string translate_where(const Table& t, const std::string& where, std::deque<StringTest>& tests) {
    for (std::size_t i = 0; i < where.size(); ++i) {
        if (where[i] != '=') continue;
        const bool joined = (i > 0 && std::strchr("=!<>", where[i - 1])) || (i + 1 < where.size() && where[i + 1] == '=');
        if (!joined)
            throw ConfigError("--where", fmt::format("error in --where: \"=\" at character {} of \"{}\"; compare with \"==\"",
                                                     i + 1, where));
    }
    std::string expr = where;
    const std::pair<const char*, const char*> words[] = {{"\\band\\b", "&&"}, {"\\bor\\b", "||"}, {"\\bnot\\b", "!"}};
    for (const auto& [word, op] : words) expr = std::regex_replace(expr, std::regex(word, std::regex::icase), op);
    const std::regex str_cmp("([A-Za-z_][A-Za-z0-9_.]*)\\s*(==|!=)\\s*\"([^\"]*)\"");
    std::string out;
    auto begin = std::sregex_iterator(expr.begin(), expr.end(), str_cmp);
    std::size_t last = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        const int c = t.index(m[1]);
        if (c < 0 || !t.is_string(static_cast<std::size_t>(c)))
            throw ConfigError("--where", fmt::format("error in --where: \"{}\" is not a string column; string columns "
                                                     "compare with \"==\" or \"!=\" to a quoted text", m[1].str()));
        tests.push_back({static_cast<std::size_t>(c), m[3]});
        out += expr.substr(last, static_cast<std::size_t>(m.position(0)) - last);
        out += fmt::format("(_s{} {} 1)", tests.size() - 1, m[2].str());
        last = static_cast<std::size_t>(m.position(0) + m.length(0));
    }
    return out + expr.substr(last);
}

// Rows whose --where expression is non-zero.
std::vector<std::size_t> filter(const Table& t, const std::string& where) {
    std::vector<std::size_t> rows(t.rows);
    std::iota(rows.begin(), rows.end(), 0);
    if (where.empty()) return rows;
    std::deque<StringTest> tests;  // stable addresses for muparser's variables
    const std::string expr = translate_where(t, where, tests);
    mu::Parser p;
    std::vector<double> slot(t.columns.size(), 0.0);
    std::vector<std::size_t> keep;
    try {
        for (std::size_t c = 0; c < t.columns.size(); ++c) {
            if (t.is_string(c)) continue;
            // A name muparser cannot take (a space in an axis' name) is not selectable in --where.
            try { p.DefineVar(t.columns[c].name, &slot[c]); } catch (const mu::Parser::exception_type&) {}
        }
        for (std::size_t k = 0; k < tests.size(); ++k) p.DefineVar(fmt::format("_s{}", k), &tests[k].value);
        // Logical not (muparser has none built in), binding as unary minus does.
        p.DefineInfixOprt("!", [](double x) { return x == 0.0 ? 1.0 : 0.0; });
        p.SetExpr(expr);
        p.Eval();  // reports unknown names and syntax errors before any row
        for (std::size_t r : rows) {
            for (std::size_t c = 0; c < t.columns.size(); ++c)
                if (!t.is_string(c)) slot[c] = t.numbers[c][r];
            for (StringTest& s : tests) s.value = t.strings[s.column][r] == s.text ? 1.0 : 0.0;
            if (p.Eval() != 0.0) keep.push_back(r);
        }
    } catch (const mu::Parser::exception_type& e) {
        if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN) {
            const int c = t.index(e.GetToken());
            if (c >= 0)
                throw ConfigError("--where", fmt::format("error in --where: \"{0}\" is a string column: compare it with "
                                                         "\"==\" or \"!=\" to a quoted text, e.g. --where '{0} == \"{1}\"'",
                                                         e.GetToken(), t.rows > 0 ? t.strings[c][0] : "ok"));
            throw ConfigError("--where", fmt::format("error in --where: unknown column \"{}\"; numeric columns are: {}",
                                                     e.GetToken(), names_of(t, true)));
        }
        throw ConfigError("--where", fmt::format("error in --where: malformed expression \"{}\": {}", where, e.GetMsg()));
    }
    return keep;
}

// One CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

// A number exactly: integers as integers, doubles as their shortest round-trip text.
std::string exact(const Table& t, std::size_t c, std::size_t r) {
    const double x = t.numbers[c][r];
    if (t.columns[c].dtype == "int64") return fmt::format("{}", static_cast<long long>(x));
    return std::isnan(x) ? "nan" : fmt::format("{}", x);
}

std::string cell(const Table& t, std::size_t c, std::size_t r) {
    if (t.is_string(c)) return t.strings[c][r];
    const double x = t.numbers[c][r];
    if (t.columns[c].dtype == "int64") return fmt::format("{}", static_cast<long long>(x));
    return std::isnan(x) ? "nan" : fmt::format("{:.6g}", x);
}

// The /points columns an extra table lacks, appended to it row by row through point_id.
void join_points(QueryTable& q, const Table& points) {
    Table& t = q.t;
    const int id = t.index("point_id"), pid = points.index("point_id");
    if (id < 0 || pid < 0) return;
    std::map<double, std::size_t> row_of;
    for (std::size_t r = 0; r < points.rows; ++r) row_of[points.numbers[pid][r]] = r;
    for (std::size_t c = 0; c < points.columns.size(); ++c) {
        if (t.index(points.columns[c].name) >= 0) continue;
        t.columns.push_back(points.columns[c]);
        t.numbers.emplace_back();
        t.strings.emplace_back();
        for (std::size_t r = 0; r < t.rows; ++r) {
            const auto it = row_of.find(t.numbers[id][r]);
            if (points.is_string(c)) t.strings.back().push_back(it == row_of.end() ? "" : points.strings[c][it->second]);
            else t.numbers.back().push_back(it == row_of.end() ? NAN : points.numbers[c][it->second]);
        }
    }
}

// The table asked for: a sweep's (by default /points; an extra table joined with /points) or a
// run file's (by default its history). Anything but a results table is bad input (exit 2).
QueryTable read_query_table(QueryArgs& a) {
    try {
        QueryTable q;
        q.run_file = is_run_file(a.file);
        if (q.run_file) {
            if (a.table.empty()) a.table = run_file_tables(a.file).front();
            q.t = read_run_table(a.file, a.table);
            q.own = q.t.columns.size();
            return q;
        }
        if (a.table.empty()) a.table = "points";
        q.t = read_table(a.file, a.table);
        q.own = q.t.columns.size();
        if (a.table != "points") join_points(q, read_table(a.file, "points"));
        return q;
    } catch (const std::runtime_error& e) {
        throw ConfigError("file", fmt::format("error: {}", e.what()));
    }
}

void describe(const QueryTable& q, const QueryArgs& a) {
    if (q.run_file) {
        std::string tables;
        for (const std::string& n : run_file_tables(a.file)) tables += (tables.empty() ? "" : ", ") + n;
        fmt::print("{}: run file; table {} with {} rows (tables: {})\n", a.file, a.table, q.t.rows, tables);
    } else {
        fmt::print("{}: /{} with {} rows (points done {} of {}, complete: {})\n", a.file, a.table, q.t.rows,
                   read_root_attribute(a.file, "points_done"), read_root_attribute(a.file, "points_total"),
                   read_root_attribute(a.file, "complete"));
    }
    for (std::size_t i = 0; i < q.t.columns.size(); ++i) {
        if (i == q.own) fmt::print("  joined from /points by point_id:\n");
        const Column& c = q.t.columns[i];
        fmt::print("  {:<36} {:<9} {:<8} {}\n", c.name, c.dtype, c.unit.empty() ? "-" : c.unit, c.description);
    }
}

// --sort: by a column, descending with a leading '-'; rows that compare equal keep their order.
void sort_rows(const Table& t, const std::string& sort, std::vector<std::size_t>& rows) {
    const bool desc = sort[0] == '-';
    const std::string name = desc ? sort.substr(1) : sort;
    const int c = t.index(name);
    if (c < 0) throw ConfigError("--sort", fmt::format("error in --sort: unknown column \"{}\"; columns are: {}", name, names_of(t)));
    std::stable_sort(rows.begin(), rows.end(), [&](std::size_t x, std::size_t y) {
        if (t.is_string(static_cast<std::size_t>(c))) return desc ? t.strings[c][y] < t.strings[c][x] : t.strings[c][x] < t.strings[c][y];
        return desc ? t.numbers[c][y] < t.numbers[c][x] : t.numbers[c][x] < t.numbers[c][y];
    });
}

// --select's columns in its order, or the table's own columns.
std::vector<std::size_t> selected_columns(const QueryTable& q, const std::string& select) {
    const Table& t = q.t;
    std::vector<std::size_t> cols;
    if (select.empty()) {
        cols.resize(q.own);
        std::iota(cols.begin(), cols.end(), 0);
        return cols;
    }
    for (const std::string& name : split_list(select)) {
        const int c = t.index(name);
        if (c < 0) throw ConfigError("--select", fmt::format("error in --select: unknown column \"{}\"; columns are: {}", name, names_of(t)));
        cols.push_back(static_cast<std::size_t>(c));
    }
    return cols;
}

// Keys in column order, integers as integers, doubles exactly (shortest round trip).
void print_json(const Table& t, const std::vector<std::size_t>& rows, const std::vector<std::size_t>& cols) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (std::size_t r : rows) {
        nlohmann::ordered_json o = nlohmann::ordered_json::object();
        for (std::size_t c : cols) {
            const double x = t.is_string(c) ? 0.0 : t.numbers[c][r];
            if (t.is_string(c)) o[t.columns[c].name] = t.strings[c][r];
            else if (std::isnan(x)) o[t.columns[c].name] = nullptr;
            else if (t.columns[c].dtype == "int64") o[t.columns[c].name] = static_cast<std::int64_t>(x);
            else o[t.columns[c].name] = x;
        }
        out.push_back(o);
    }
    std::cout << out.dump() << '\n';
}

// The unit of a column as a header cell ("-" for text).
std::string unit_of(const Column& c) { return c.unit.empty() ? "-" : c.unit; }

void print_csv(const Table& t, const std::vector<std::size_t>& rows, const std::vector<std::size_t>& cols, bool units) {
    for (std::size_t i = 0; i < cols.size(); ++i) fmt::print("{}{}", i ? "," : "", csv_field(t.columns[cols[i]].name));
    fmt::print("\n");
    if (units) {
        for (std::size_t i = 0; i < cols.size(); ++i) fmt::print("{}{}", i ? "," : "", csv_field(unit_of(t.columns[cols[i]])));
        fmt::print("\n");
    }
    for (std::size_t r : rows) {
        for (std::size_t i = 0; i < cols.size(); ++i) {
            const std::size_t c = cols[i];
            fmt::print("{}{}", i ? "," : "", t.is_string(c) ? csv_field(t.strings[c][r]) : exact(t, c, r));
        }
        fmt::print("\n");
    }
}

// Right-aligned columns as wide as their widest cell.
void print_aligned(const Table& t, const std::vector<std::size_t>& rows, const std::vector<std::size_t>& cols, bool units) {
    std::vector<std::size_t> width;
    for (std::size_t c : cols) {
        std::size_t w = std::max(t.columns[c].name.size(), units ? unit_of(t.columns[c]).size() + 2 : 0);
        for (std::size_t r : rows) w = std::max(w, cell(t, c, r).size());
        width.push_back(w);
    }
    for (std::size_t i = 0; i < cols.size(); ++i) fmt::print("{:>{}} ", t.columns[cols[i]].name, width[i]);
    fmt::print("\n");
    if (units) {
        for (std::size_t i = 0; i < cols.size(); ++i) fmt::print("{:>{}} ", "(" + unit_of(t.columns[cols[i]]) + ")", width[i]);
        fmt::print("\n");
    }
    for (std::size_t r : rows) {
        for (std::size_t i = 0; i < cols.size(); ++i) fmt::print("{:>{}} ", cell(t, cols[i], r), width[i]);
        fmt::print("\n");
    }
}

}  // namespace

void register_query(CLI::App& app) {
    auto a = std::make_shared<QueryArgs>();
    CLI::App* sub = app.add_subcommand("query", "Filter, select, sort and print a table of a sweep's or a run's file");
    sub->add_option("file", a->file, "results file written by hxtube sweep, or a run file written by hxtube run")
        ->required()->check(CLI::ExistingFile);
    std::string tables, run_tables;
    for (const auto& an : default_analyses())
        for (const TableSpec& t : an->table_specs()) tables += ", " + t.name;
    for (const std::string& n : run_file_table_names()) run_tables += (run_tables.empty() ? "" : ", ") + n;
    sub->add_option("--table", a->table,
                    "a sweep's: points (default)" + tables + " (these with the /points columns by point_id); a run's: " +
                        run_tables + " (by default the first the file holds)");
    sub->add_flag("--describe", a->describe, "list the columns with their units");
    sub->add_option("--where", a->where, "filter, e.g. \"K_N_per_m >= 1e7 and zeta > 0.02\"");
    sub->add_option("--select", a->select, "comma-separated columns to print (default: all)");
    sub->add_option("--sort", a->sort, "column to sort by; a leading '-' sorts descending");
    sub->add_option("--format", a->format, "table, csv or json")->check(CLI::IsMember({"table", "csv", "json"}));
    sub->add_option("--limit", a->limit, "print at most this many rows");
    sub->add_flag("--units", a->units, "a second header line with each column's unit (table and csv formats)");
    add_command(sub, [a] {
        const QueryTable q = read_query_table(*a);
        const Table& t = q.t;
        if (a->describe) {
            describe(q, *a);
            return 0;
        }
        std::vector<std::size_t> rows = filter(t, a->where);
        if (!a->sort.empty()) sort_rows(t, a->sort, rows);
        if (a->limit >= 0 && rows.size() > static_cast<std::size_t>(a->limit)) rows.resize(static_cast<std::size_t>(a->limit));
        const std::vector<std::size_t> cols = selected_columns(q, a->select);
        if (a->format == "json") print_json(t, rows, cols);
        else if (a->format == "csv") print_csv(t, rows, cols, a->units);
        else print_aligned(t, rows, cols, a->units);
        return 0;
    });
}

}  // namespace hxtube
