// Every card rule of DECK.md: card images, separators, control cards, column 1, and the
// card and column each diagnostic names.
#include "card/reader.hpp"

#include <gtest/gtest.h>

#include "card/data_text.hpp"

namespace dynalist::card {
namespace {

struct Read {
  diag::Sink sink;
  CardDeck deck;
  explicit Read(std::string_view bytes, ReadOptions o = {}) {
    deck = read_cards("d.deck", bytes, o, sink);
  }
  std::vector<diag::Diagnostic> of(diag::Severity s) const {
    std::vector<diag::Diagnostic> out;
    for (const auto& d : sink.all())
      if (d.severity == s) out.push_back(d);
    return out;
  }
  std::vector<diag::Diagnostic> errors() const { return of(diag::Severity::error); }
  std::vector<diag::Diagnostic> warnings() const { return of(diag::Severity::warning); }
  std::vector<diag::Diagnostic> notes() const { return of(diag::Severity::note); }
};

TEST(CardImages, ShortCardsAreBlankFilledTo80Columns) {
  Read r(" TITLE\n $START NTYPE=4,$END\n");
  ASSERT_EQ(r.deck.cards.size(), 2u);
  EXPECT_EQ(r.deck.cards[0].image.size(), 80u);
  EXPECT_EQ(r.deck.cards[0].image, " TITLE" + std::string(74, ' '));
  EXPECT_EQ(r.deck.cards[1].number, 2);
  EXPECT_TRUE(r.errors().empty());
}

TEST(CardImages, EmptyLineIsABlankCardAndFinalNewlineIsOptional) {
  Read r(" A\n\n B");
  ASSERT_EQ(r.deck.cards.size(), 3u);
  EXPECT_EQ(r.deck.cards[1].image, std::string(80, ' '));
  EXPECT_EQ(r.deck.cards[2].column(2), 'B');
}

TEST(CardImages, LongerCardIsAnErrorNamingCardAndLength) {
  const std::string long_card = " " + std::string(84, 'X');
  Read r(" TITLE\n" + long_card + "\n");
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.card, 2);
  EXPECT_EQ(e[0].where.column, 81);
  EXPECT_NE(e[0].message.find("card 2 is 85 columns long"), std::string::npos) << e[0].message;
  EXPECT_EQ(e[0].card_image.size(), 80u);  // the card as read, shown with the caret
  EXPECT_EQ(r.deck.cards[1].image.size(), 80u);
}

TEST(CardImages, Exactly80ColumnsIsFine) {
  Read r(" " + std::string(79, 'X') + "\n");
  EXPECT_TRUE(r.errors().empty());
}

TEST(CardImages, TabIsAnErrorNamingItsColumn) {
  Read r(" NJ=4,\tNCON=2,\n");
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.card, 1);
  EXPECT_EQ(e[0].where.column, 7);
  EXPECT_NE(e[0].message.find("tab"), std::string::npos);
}

TEST(CardImages, TabsExpandToMultipleOf8ColumnStops) {
  ReadOptions o;
  o.expand_tabs = true;
  Read r(" AB\tC\n\tD\n", o);
  EXPECT_TRUE(r.errors().empty());
  EXPECT_EQ(r.deck.cards[0].column(9), 'C');
  EXPECT_EQ(r.deck.cards[0].column(4), ' ');
  EXPECT_EQ(r.deck.cards[1].column(9), 'D');
}

TEST(CardImages, ExpandedTabsStillObeyThe80ColumnRule) {
  ReadOptions o;
  o.expand_tabs = true;
  Read r(std::string(10, '\t') + "X\n", o);
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.column, 81);
  EXPECT_NE(e[0].message.find("81 columns long"), std::string::npos) << e[0].message;
}

TEST(CardImages, NonPrintableByteIsAnErrorNamingTheColumn) {
  Read r(" NJ=4\x01,\n \xC3\xA9\n");
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].where.card, 1);
  EXPECT_EQ(e[0].where.column, 6);
  EXPECT_NE(e[0].message.find("0x01"), std::string::npos);
  EXPECT_EQ(e[1].where.card, 2);
  EXPECT_EQ(e[1].where.column, 2);
  EXPECT_NE(e[1].message.find("0xC3"), std::string::npos);
  EXPECT_NE(e[1].message.find("1 more"), std::string::npos) << e[1].message;  // one per card
}

TEST(CardImages, CrlfIsAccepted) {
  Read r(" TITLE\r\n $START NTYPE=4,$END\r\n7/8/9\r\n");
  EXPECT_TRUE(r.errors().empty());
  EXPECT_EQ(r.deck.cards[0].column(7), ' ');
  EXPECT_EQ(r.deck.cards[2].kind, CardKind::end_of_record);
}

TEST(CardImages, LoneCarriageReturnInsideACardIsAnError) {
  Read r(" A\rB\n");
  ASSERT_EQ(r.errors().size(), 1u);
  EXPECT_EQ(r.errors()[0].where.column, 3);
}

TEST(CardImages, LowerCaseIsFoldedWithOneWarningPerDeck) {
  Read r(" title\n $start ntype=4,$end\n");
  EXPECT_EQ(r.deck.cards[0].image.substr(0, 6), " TITLE");
  EXPECT_EQ(r.deck.cards[1].image.substr(0, 7), " $START");
  const auto w = r.warnings();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].where.card, 1);
  EXPECT_EQ(w[0].where.column, 2);
  EXPECT_NE(w[0].message.find("lower case"), std::string::npos);
}

// Card images as modern files carry them: a byte-order mark, CRLF (above), blanks past
// column 80, a DOS end-of-file byte; each noted, none an error.
TEST(ModernFiles, ByteOrderMarkIsSkippedWithANote) {
  Read r("\xEF\xBB\xBF TITLE\n $START NTYPE=4,$END\n");
  EXPECT_TRUE(r.errors().empty());
  EXPECT_EQ(r.deck.cards[0].image.substr(0, 6), " TITLE");
  ASSERT_EQ(r.notes().size(), 3u);  // the mark, the implied 6/7/8/9, the charset
  EXPECT_EQ(r.notes()[0].where.card, 1);
  EXPECT_NE(r.notes()[0].message.find("byte-order mark"), std::string::npos);
  // Only before the first card: elsewhere it is three bytes outside printable ASCII.
  Read late(" TITLE\n\xEF\xBB\xBF $START NTYPE=4,$END\n");
  ASSERT_EQ(late.errors().size(), 1u);
  EXPECT_EQ(late.errors()[0].where.card, 2);
  EXPECT_EQ(late.errors()[0].where.column, 1);
}

TEST(ModernFiles, BlanksPastColumn80AreAcceptedWithOneNoteADeck) {
  const std::string padded = " $START NTYPE=4,$END" + std::string(75, ' ');
  Read r(" TITLE" + std::string(90, ' ') + "\n" + padded + "\n");
  EXPECT_TRUE(r.errors().empty());
  EXPECT_EQ(r.deck.cards[1].image.size(), 80u);
  int blanks = 0;
  for (const auto& n : r.notes())
    if (n.message.find("blanks past column 80") != std::string::npos) {
      ++blanks;
      EXPECT_EQ(n.where.card, 1);
      EXPECT_EQ(n.where.column, 81);
    }
  EXPECT_EQ(blanks, 1);
}

TEST(ModernFiles, ANonBlankPastColumn80StaysAnErrorAtColumn81) {
  Read r(" TITLE" + std::string(80, ' ') + "X   \n");
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.column, 81);
  EXPECT_NE(e[0].message.find("card 1 is 87 columns long"), std::string::npos) << e[0].message;
}

TEST(ModernFiles, DosEndOfFileByteAfterTheLastCardIsIgnoredWithANote) {
  for (const std::string& end : {std::string("\x1A"), std::string("\r\n\x1A"),
                                 std::string("\x1A\r\n")}) {
    Read r(" TITLE\r\n $START NTYPE=4,$END" + end);
    EXPECT_TRUE(r.errors().empty());
    ASSERT_EQ(r.deck.cards.size(), 2u);
    bool noted = false;
    for (const auto& n : r.notes()) noted = noted || n.message.find("0x1A") != std::string::npos;
    EXPECT_TRUE(noted);
  }
  // Anywhere else it is a byte outside printable ASCII.
  Read inside(" TITLE\x1A\n $START NTYPE=4,$END\n");
  ASSERT_EQ(inside.errors().size(), 1u);
  EXPECT_EQ(inside.errors()[0].where.column, 7);
}

struct SeparatorCase {
  const char* text;
  CardKind kind;
};

TEST(Separators, EveryTextForm) {
  const SeparatorCase cases[] = {
      {"7/8/9", CardKind::end_of_record},
      {"~eor", CardKind::end_of_record},
      {"~EOR", CardKind::end_of_record},
      {"~", CardKind::end_of_record},
      {"6/7/9", CardKind::end_of_file},
      {"~eof", CardKind::end_of_file},
      {"6/7/8/9", CardKind::end_of_information},
      {"~eoi", CardKind::end_of_information},
      {"}", CardKind::end_of_information},
      {"7/8/9   ", CardKind::end_of_record},
      {" 7/8/9", CardKind::data},
      {"7/8/9 X", CardKind::data},
      {"~x", CardKind::data},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(separator_kind(trim_right(c.text)), c.kind) << "'" << c.text << "'";
  }
}

TEST(Separators, LowerCaseSeparatorFormsDoNotWarn) {
  Read r("JOB.\n~eor\n T\n $START NTYPE=4,$END\n~eoi\n");
  EXPECT_TRUE(r.warnings().empty());
  EXPECT_TRUE(r.deck.had_end_of_information);
}

TEST(JobDeckSplit, ControlCardsBeforeTheFirst789) {
  Read r("$SEQUENCE,CAS.\nJOB,CM1,T1.\n7/8/9\n TITLE\n $START NTYPE=4,$END\n6/7/8/9\n");
  ASSERT_EQ(r.deck.cards.size(), 6u);
  EXPECT_EQ(r.deck.cards[0].kind, CardKind::control);
  EXPECT_EQ(r.deck.cards[1].kind, CardKind::control);
  EXPECT_EQ(r.deck.cards[2].kind, CardKind::end_of_record);
  EXPECT_EQ(r.deck.cards[3].kind, CardKind::data);
  EXPECT_EQ(r.deck.cards[5].kind, CardKind::end_of_information);
  EXPECT_TRUE(r.deck.had_separators);
  EXPECT_TRUE(r.deck.had_end_of_information);
  EXPECT_TRUE(r.sink.all().size() == 1u);  // the charset note only
  EXPECT_EQ(r.deck.control_cards().size(), 2u);
  EXPECT_EQ(r.deck.data_cards().size(), 2u);
}

TEST(JobDeckSplit, DynalistInputAloneIsAccepted) {
  Read r(" TITLE\n $START NTYPE=4,$END\n");
  EXPECT_FALSE(r.deck.had_separators);
  EXPECT_EQ(r.deck.data_cards().size(), 2u);
  EXPECT_TRUE(r.errors().empty());
}

TEST(JobDeckSplit, MissingEndOfInformationIsImpliedWithANote) {
  Read r(" TITLE\n $START NTYPE=4,$END\n");
  EXPECT_FALSE(r.deck.had_end_of_information);
  bool found = false;
  for (const auto& n : r.notes())
    if (n.message.find("6/7/8/9") != std::string::npos) {
      found = true;
      EXPECT_EQ(n.where.card, 2);
    }
  EXPECT_TRUE(found);
}

TEST(JobDeckSplit, CardsAfterEndOfInformationAreIgnoredWithAWarning) {
  Read r(" T\n $START NTYPE=4,$END\n6/7/8/9\n MORE\n MORE\n");
  EXPECT_EQ(r.deck.cards[3].kind, CardKind::ignored);
  EXPECT_EQ(r.deck.cards[4].kind, CardKind::ignored);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_EQ(r.warnings()[0].where.card, 4);
}

TEST(JobDeckSplit, SecondRecordIsIgnoredWithAWarning) {
  Read r("JOB.\n7/8/9\n T\n $START NTYPE=4,$END\n7/8/9\n OTHER DATA\n6/7/8/9\n");
  EXPECT_EQ(r.deck.cards[5].kind, CardKind::ignored);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_EQ(r.warnings()[0].where.card, 6);
}

TEST(ColumnOne, DollarInColumnOneIsAnError) {
  Read r(" TITLE\n$START NTYPE=4,$END\n");
  const auto e = r.errors();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.card, 2);
  EXPECT_EQ(e[0].where.column, 1);
  EXPECT_EQ(e[0].message, "card 2: '$' in column 1; DYNALIST cards start in column 2");
  EXPECT_EQ(e[0].card_image, "$START NTYPE=4,$END");
}

TEST(ColumnOne, OtherNonBlankColumnOneIsAWarning) {
  Read r("XTITLE\n $START NTYPE=4,$END\n");
  EXPECT_TRUE(r.errors().empty());
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_EQ(r.warnings()[0].where.card, 1);
  EXPECT_EQ(r.warnings()[0].where.column, 1);
}

TEST(ColumnOne, ControlCardsStartInColumnOne) {
  Read r("$SEQUENCE,CAS.\n7/8/9\n T\n");
  EXPECT_TRUE(r.errors().empty());
  EXPECT_TRUE(r.warnings().empty());
}

TEST(Diagnostics, PrintedFormShowsCardAndCaret) {
  Read r(" TITLE\n NJ=4,\tX\n");
  ASSERT_EQ(r.errors().size(), 1u);
  const std::string text = diag::format(r.errors()[0]);
  EXPECT_NE(text.find("d.deck:2:7: error: tab character in column 7"), std::string::npos) << text;
  EXPECT_NE(text.find("\n   NJ=4, X\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n        ^\n"), std::string::npos) << text;
}

TEST(DataTextMap, OffsetsMapBackToCardAndColumn) {
  Read r("JOB.\n7/8/9\n TITLE\n $START\n   NJ=4,\n");
  auto cards = r.deck.data_cards();
  cards.erase(cards.begin());  // the title card
  DataText text("d.deck", cards);
  ASSERT_EQ(text.text().size(), 160u);
  EXPECT_EQ(text.text().substr(0, 6), "$START");
  EXPECT_EQ(text.text()[79], '\n');
  diag::SourceRef at = text.locate(0);
  EXPECT_EQ(at.card, 4);
  EXPECT_EQ(at.column, 2);
  const std::size_t nj = text.text().find("NJ");
  at = text.locate(nj);
  EXPECT_EQ(at.card, 5);
  EXPECT_EQ(at.column, 4);
  EXPECT_EQ(at.file, "d.deck");
  at = text.locate(text.text().size());
  EXPECT_EQ(at.card, 5);
  EXPECT_EQ(at.column, 81);
}

}  // namespace
}  // namespace dynalist::card
