#include <hfpd/errors.h>
#include <hfpd/input_check.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <map>
#include <sstream>
#include <vector>

namespace hfpd
{
  using dealii::ParameterHandler;

  std::string
  demangle_json_key(const std::string &s)
  {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i] == '_' && i + 2 < s.size())
        {
          out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
          i += 2;
        }
      else
        out += s[i];
    return out;
  }

  namespace
  {
    std::string
    trim(const std::string &s)
    {
      const auto begin = s.find_first_not_of(" \t\r\n");
      if (begin == std::string::npos)
        return "";
      return s.substr(begin, s.find_last_not_of(" \t\r\n") - begin + 1);
    }

    std::string
    names_in(const boost::property_tree::ptree &node, const bool entries)
    {
      std::string list;
      for (const auto &[key, child] : node)
        if (child.get_optional<std::string>("value").has_value() == entries)
          list +=
            (list.empty() ? "" : ", ") + ("'" + demangle_json_key(key) + "'");
      return list.empty() ? "(none)" : list;
    }
  } // namespace

  std::string
  message_of(const dealii::ExceptionBase &e)
  {
    std::ostringstream s;
    e.print_info(s);
    return trim(s.str());
  }

  unsigned int
  check_names(ParameterHandler  &prm,
              const std::string &text,
              const std::string &name,
              const bool         with_line_numbers)
  {
    std::stringstream json;
    prm.print_parameters(json, ParameterHandler::JSON);
    boost::property_tree::ptree tree;
    boost::property_tree::read_json(json, tree);
    std::vector<const boost::property_tree::ptree *> stack = {&tree};
    std::vector<std::string>                         path;

    const auto where = [&]() {
      std::string w;
      for (const auto &p : path)
        w += (w.empty() ? "" : "/") + p;
      return w.empty() ? std::string("the top level") :
                         "subsection '" + w + "'";
    };
    const auto find =
      [&](const std::string &wanted,
          const bool         entry) -> const boost::property_tree::ptree * {
      for (const auto &[key, child] : *stack.back())
        if (demangle_json_key(key) == wanted &&
            child.get_optional<std::string>("value").has_value() == entry)
          return &child;
      return nullptr;
    };

    // Where each entry was set: ParameterHandler keeps the last of two
    // settings without a word, so a scene edited in two places would run
    // with whichever comes later.
    std::map<std::string, unsigned int> set_at;
    std::istringstream                  in(text);
    std::string                         line, joined;
    unsigned int                        number = 0, start = 0;
    while (std::getline(in, line))
      {
        ++number;
        line = line.substr(0, line.find('#'));
        if (joined.empty())
          start = number;
        if (!trim(line).empty() && trim(line).back() == '\\')
          {
            joined += trim(line).substr(0, trim(line).size() - 1) + " ";
            continue;
          }
        line = trim(joined + line);
        joined.clear();
        const std::string at =
          with_line_numbers ?
            "line " + std::to_string(start) + " of '" + name + "': " :
            name + ": ";
        if (line.rfind("subsection ", 0) == 0)
          {
            const std::string sub   = trim(line.substr(11));
            const auto       *child = find(sub, false);
            if (!child)
              throw InputError(
                at + "there is no subsection '" + sub + "' in " + where() +
                "; allowed: " + names_in(*stack.back(), false) + ".");
            stack.push_back(child);
            path.push_back(sub);
          }
        else if (line == "end" && stack.size() > 1)
          {
            stack.pop_back();
            path.pop_back();
          }
        else if (line.rfind("set ", 0) == 0)
          {
            const std::string entry = trim(line.substr(4, line.find('=') - 4));
            if (!find(entry, true))
              throw InputError(
                at + "there is no entry '" + entry + "' in " + where() +
                "; allowed: " + names_in(*stack.back(), true) + ".");
            std::string full;
            for (const auto &p : path)
              full += p + "/";
            full += entry;
            const auto [first, is_new] = set_at.emplace(full, start);
            if (!is_new)
              throw InputError(at + "entry '" + full +
                               "' is set a second time (first on line " +
                               std::to_string(first->second) +
                               "); only the last setting would count. "
                               "Keep one of them.");
          }
      }
    return set_at.size();
  }
} // namespace hfpd
