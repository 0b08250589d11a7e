// Banner, card echo, error block and dayfile. Each record's FORMAT is quoted beside it.
#include "listing/job_blocks.hpp"

#include <sstream>

#include "listing/edit.hpp"
#include "listing/text.hpp"

namespace dynalist::listing {
namespace {

constexpr std::size_t kCardColumns = 80;
constexpr std::size_t kMessageWidth = 120;
// The dayfile's time stamp column. DYNALIST keeps no wall clock, so that a listing is
// reproducible: the stamp is the job clock at its start.
constexpr const char* kStamp = "00.00.00.";

const std::string kStars(100, '*');

void print_boxed(Printer& p, const std::string& text) {
  p.single("*  " + text);
}

}  // namespace

void print_banner(Printer& p, const std::string& title, const std::string& version,
                  const std::string& date) {
  p.new_page(kStars);  // (1H1,100(1H*))
  print_boxed(p, "DYNALIST  -  COMPLEX MODES OF DAMPED LINEAR SYSTEMS BY COMPONENT MODE SYNTHESIS");
  print_boxed(p, "RAIL VEHICLE LATERAL DYNAMICS.  A RE-CREATION OF THE 1974 CDC 6600 PROGRAM.");
  // (1H ,3H*  ,9HVERSION  ,A) and (1H ,3H*  ,9HDATE     ,A)
  print_boxed(p, "VERSION  " + upper_printable(version).substr(0, kMessageWidth));
  print_boxed(p, "DATE     " + upper_printable(date).substr(0, kMessageWidth));
  p.single(kStars);
  // (1H0,7HTITLE  ,A): a title longer than a line (JSON input has no card width) wraps
  const std::vector<std::string> lines =
      wrap(title.empty() ? std::string("(NO TITLE CARD)") : printable(title), kMessageWidth);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    p.line(k == 0 ? '0' : ' ', (k == 0 ? "TITLE  " : "       ") + lines[k]);
  }
}

void print_deck_echo(Printer& p, const std::vector<std::string>& card_images) {
  p.new_page("CARD IMAGES OF THE INPUT DECK");  // (1H1,29HCARD IMAGES OF THE INPUT DECK)
  std::string ruler;
  for (int tens = 1; tens <= 8; ++tens) ruler += "----+----" + std::to_string(tens);
  p.skip(" CARD  " + ruler);  // (1H0,7H CARD  ,80A1)
  int number = 0;
  for (const std::string& image : card_images) {
    ++number;
    p.single(format_i(number, 5) + "  " +
             printable(image.substr(0, std::min(image.size(), kCardColumns))));  // (1X,I5,2X,80A1)
    if (image.size() > kCardColumns) {
      // (1H ,7X,...) the reader ignores these columns; say so rather than hide them
      p.single(std::string(7, ' ') + "(" + std::to_string(image.size() - kCardColumns) +
               " CHARACTERS BEYOND COLUMN 80 NOT ECHOED)");
    }
  }
  p.skip(format_i(number, 5) + " CARDS READ.");  // (1H0,I5,12H CARDS READ.)
}

namespace {

void print_reason(Printer& p, const std::string& why) {
  const std::vector<std::string> lines = wrap(upper_printable(why), kMessageWidth);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    p.single((k == 0 ? "REASON  " : "        ") + lines[k]);  // (1H ,8HREASON  ,A)
  }
}

// A label and a text wrapped under it (case kept), no wider than the REASON lines.
void print_labelled(Printer& p, const std::string& label, const std::string& text) {
  const std::size_t width = kMessageWidth + std::string("REASON  ").size() - label.size();
  const std::vector<std::string> lines = wrap(printable(text), width);
  for (std::size_t k = 0; k < lines.size(); ++k)
    p.single((k == 0 ? label : std::string(label.size(), ' ')) + lines[k]);
}

}  // namespace

void print_error_block(Printer& p, int card, std::string why) {
  p.skip(kStars);  // (1H0,100(1H*))
  if (card > 0) {
    p.single("JOB STOPPED AT CARD" + format_i(card, 6));  // (1H ,19HJOB STOPPED AT CARD,I6)
  } else {
    p.single("JOB STOPPED (CARD NOT KNOWN)");
  }
  print_reason(p, why);
  p.single(kStars);
}

void print_error_block(Printer& p, InputForm form, const diag::SourceRef& where, std::string why) {
  if (form == InputForm::deck) {
    print_error_block(p, where.card, std::move(why));
    return;
  }
  p.skip(kStars);  // (1H0,100(1H*))
  if (!where.json_path.empty()) {
    print_labelled(p, "JOB STOPPED AT JSON VALUE ", where.json_path);  // (1H ,26H...,A)
  } else {
    p.single("JOB STOPPED IN THE JSON MODEL (NO VALUE NAMED)");
  }
  if (!where.file.empty()) print_labelled(p, "MODEL   ", where.file);  // (1H ,8HMODEL   ,A)
  print_reason(p, why);
  p.single(kStars);
}

std::string dayfile_cpu_line(double cpu_seconds) {
  return std::string(" ") + kStamp + "CPU SECONDS" + format_f(cpu_seconds, 12, 3);
}

void print_dayfile(Printer& p, const deck::JobDeck& job, double cpu_seconds, long long cm_words,
                   std::string status) {
  p.new_page("DAYFILE");  // (1H1,7HDAYFILE)
  p.skip("");
  for (const deck::ControlCard& card : job.control_cards) {
    for (const std::string& part : wrap(upper_printable(card.text), kMessageWidth)) {
      p.single(kStamp + part);  // (1H ,9A1,A)
    }
  }
  if (job.control_cards.empty())
    p.single(std::string(kStamp) + "DYNALIST INPUT ONLY, NO CONTROL CARDS.");
  std::istringstream lines(status);
  for (std::string line; std::getline(lines, line);) {
    for (const std::string& part : wrap(upper_printable(line), kMessageWidth))
      p.single(kStamp + part);
  }
  if (cm_words > 0) {
    p.single(kStamp + ("CM" + format_i(cm_words, 10) + " WORDS."));  // (1H ,9A1,2HCM,I10,7H WORDS.)
  }
  if (job.job && job.job->time_limit_seconds) {
    p.single(kStamp + ("T " + format_i(*job.job->time_limit_seconds, 10) + " SECONDS ALLOWED."));
  }
  p.line(' ', dayfile_cpu_line(cpu_seconds).substr(1));  // (1H ,9A1,11HCPU SECONDS,F12.3)
}

}  // namespace dynalist::listing
