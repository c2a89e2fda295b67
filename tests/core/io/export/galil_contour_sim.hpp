#pragma once
// A small Galil DMC interpreter for the contour commands, written from the command reference
// (not from the exporter): it runs a program line by line against a contour buffer and reports
// what a controller would do with it.
//
// Modelled: `#LABEL`, `'` comments, `;`-separated commands; TM n (servo sample time, µs);
// CM X; DT n (n = 1 … 8: segment time 2^n·TM; n = -1: pause, the buffer can be pre-loaded; a
// positive DT resumes); CD [,…]n (|n| <= 32762, counts) and CD [,…]0=0 (end of the contour),
// each taking one of the 511 buffer places; _CM = free places (511: empty); JP #L,cond with
// cond _CM<k, _CM<>k or _TM<>x; JS #L / EN (subroutine return, or end of the program); WT ms;
// MG "text"[,operand]. Every command takes `command_time` of controller time; meanwhile the
// contour consumes one segment per 2^DT·TM.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace flexteach::io::exporting::test {

struct GalilSimResult {
  std::string error;                  // a command the controller would reject / overflow
  std::vector<std::int64_t> played;   // increments in the order the contour executed them
  std::vector<std::string> messages;  // MG output
  std::size_t max_fill = 0;           // most segments ever in the buffer
  std::size_t dry = 0;                // times a segment was due and the buffer was empty
  double tm_during_motion = 0.0;      // µs, TM when the contour started
  double motion_time = 0.0;           // s, from the start of the contour to its end marker
  bool finished = false;              // the end marker was executed
};

class GalilSim {
 public:
  GalilSim(double controller_tm_us, double command_time_s)
      : tm_(controller_tm_us), command_time_(command_time_s) {}

  GalilSimResult run(const std::string& program) {
    parse(program);
    std::size_t pc = 0;
    for (std::size_t steps = 0; pc < cmds_.size(); ++steps) {
      if (steps > 50'000'000 || !r_.error.empty()) break;
      advance(command_time_);
      const std::string c = cmds_[pc++];
      if (c == "EN") {
        if (stack_.empty()) break;
        pc = stack_.back();
        stack_.pop_back();
      } else if (c.rfind("JS ", 0) == 0) {
        stack_.push_back(pc);
        pc = label(c.substr(3));
      } else if (c.rfind("JP ", 0) == 0) {
        const auto comma = c.find(',');
        if (condition(c.substr(comma + 1))) pc = label(c.substr(3, comma - 3));
      } else {
        execute(c);
      }
    }
    // Let the contour play out what is left in the buffer (a program may end before it).
    for (int i = 0; i < 10'000'000 && running() && !buffer_.empty(); ++i) advance(command_time_);
    return r_;
  }

 private:
  static constexpr std::size_t kBuffer = 511;
  struct Entry {
    std::int64_t inc = 0;
    bool end = false;
  };

  void parse(const std::string& program) {
    std::istringstream in(program);
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '\'') continue;
      if (line.size() > 80) r_.error = "line longer than 80 characters: " + line;
      std::stringstream ss(line);
      for (std::string cmd; std::getline(ss, cmd, ';');) {
        while (!cmd.empty() && cmd.front() == ' ') cmd.erase(cmd.begin());
        while (!cmd.empty() && cmd.back() == ' ') cmd.pop_back();
        if (cmd.empty()) continue;
        if (cmd[0] == '#') {
          labels_[cmd] = cmds_.size();
        } else {
          cmds_.push_back(cmd);
        }
      }
    }
  }
  std::size_t label(const std::string& name) {
    const auto it = labels_.find(name);
    if (it == labels_.end()) {
      r_.error = "no label " + name;
      return cmds_.size();
    }
    return it->second;
  }
  [[nodiscard]] bool running() const { return contour_ && dt_ > 0; }
  [[nodiscard]] double segmentTime() const { return std::ldexp(tm_ * 1e-6, dt_); }

  void advance(double dt) {
    if (!running()) return;
    clock_ += dt;
    while (running() && clock_ >= segmentTime()) {
      clock_ -= segmentTime();
      if (buffer_.empty()) {
        ++r_.dry;
        continue;
      }
      const Entry e = buffer_.front();
      buffer_.pop_front();
      elapsed_ += segmentTime();
      if (e.end) {
        contour_ = false;
        r_.finished = true;
        r_.motion_time = elapsed_;
        buffer_.clear();
      } else {
        r_.played.push_back(e.inc);
      }
    }
  }

  bool condition(const std::string& cond) {
    const auto num = [&](std::size_t at) { return std::stod(cond.substr(at)); };
    const double free_places = static_cast<double>(kBuffer - buffer_.size());
    if (cond.rfind("_CM<>", 0) == 0) return free_places != num(5);
    if (cond.rfind("_CM<", 0) == 0) return free_places < num(4);
    if (cond.rfind("_TM<>", 0) == 0) return tm_ != num(5);
    r_.error = "condition not modelled: " + cond;
    return false;
  }

  void execute(const std::string& c) {
    const std::string op = c.substr(0, 2);
    const std::string arg = c.size() > 3 ? c.substr(3) : "";
    if (op == "TM") {
      tm_ = std::stod(arg);
    } else if (op == "CM") {
      if (arg.size() != 1 || arg[0] < 'A' || arg[0] > 'H') r_.error = "bad CM " + arg;
      axis_ = arg.empty() ? 'A' : arg[0];
      contour_ = true;
      dt_ = 1;  // default DT
      elapsed_ = clock_ = 0.0;
    } else if (op == "DT") {
      const int n = std::stoi(arg);
      if (n != -1 && (n < 1 || n > 8)) r_.error = "DT out of range: " + arg;
      if (n > 0 && dt_ < 0) r_.tm_during_motion = tm_;  // the pre-loaded contour starts
      dt_ = n;
    } else if (op == "CD") {
      contourData(arg);
    } else if (op == "WT") {
      advance(std::stod(arg) * 1e-3);
    } else if (op == "MG") {
      r_.messages.push_back(
          arg + (c.find(",_TM") != std::string::npos ? " " + std::to_string(tm_) : std::string()));
    } else {
      r_.error = "command not modelled: " + c;
    }
  }

  void contourData(const std::string& arg) {
    if (!contour_) {
      r_.error = "CD outside contour mode";
      return;
    }
    const std::string commas(static_cast<std::size_t>(axis_ - 'A'), ',');
    if (arg.rfind(commas, 0) != 0 || arg.substr(commas.size()).find(',') != std::string::npos) {
      r_.error = "CD for another axis: " + arg;
      return;
    }
    const std::string v = arg.substr(commas.size());
    if (buffer_.size() >= kBuffer) {
      r_.error = "contour buffer overflow (511 segments) at CD " + arg;
      return;
    }
    Entry e;
    if (v == "0=0") {
      e.end = true;
    } else {
      std::size_t used = 0;
      e.inc = std::stoll(v, &used);
      if (used != v.size() || e.inc > 32762 || e.inc < -32762) {
        r_.error = "CD argument out of the documented range ±32762: " + v;
        return;
      }
    }
    if (dt_ > 0 && r_.tm_during_motion == 0.0) r_.tm_during_motion = tm_;
    buffer_.push_back(e);
    r_.max_fill = std::max(r_.max_fill, buffer_.size());
  }

  double tm_;
  double command_time_;
  std::vector<std::string> cmds_;
  std::map<std::string, std::size_t> labels_;
  std::vector<std::size_t> stack_;
  std::deque<Entry> buffer_;
  bool contour_ = false;
  int dt_ = 0;
  char axis_ = 'A';
  double clock_ = 0.0, elapsed_ = 0.0;
  GalilSimResult r_;
};

}  // namespace flexteach::io::exporting::test
