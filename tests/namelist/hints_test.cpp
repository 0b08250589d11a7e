// The grammar's repair hints for OCR'd cards: each misread the report's scan shows, the
// error it gives, its hint and its fix-it (card, column, old and new text); that the parse
// goes on as if the card were repaired; and the repairs of namelist/repair.hpp on their own.
#include <gtest/gtest.h>

#include "namelist/repair.hpp"
#include "parsed.hpp"

namespace dynalist::namelist {
namespace {

using testing::Parsed;

struct Hint {
  const char* what;
  std::vector<std::string> cards;  // after the title card
  int card, column;                // of the error
  const char* hint;
  int fix_card, fix_column;
  const char* old_text;
  const char* new_text;
};

TEST(Hints, EachMisreadOfTheScanCarriesItsRepair) {
  const std::vector<Hint> table = {
      {"$ read as S: a group end",
       {" $START NTYPE=4,", " SEND"},
       3,
       2,
       "did you mean $END?",
       3,
       2,
       "S",
       "$"},
      {"... after the list's ','",
       {" $START NTYPE=1,NEWTAP=0,", " SEND"},
       3,
       2,
       "did you mean $END?",
       3,
       2,
       "S",
       "$"},
      {"... in the value's token",
       {" $START NTYPE=4.SEND"},
       2,
       17,
       "did you mean $END?",
       2,
       17,
       "S",
       "$"},
      {"... a group head", {" SSTART NTYPE=4,$END"}, 2, 2, "did you mean $START?", 2, 2, "S", "$"},
      {"... $COMPO", {" SCOMPO NJ=1,$"}, 2, 2, "did you mean $COMPO?", 2, 2, "S", "$"},
      {"... $EDITT", {" SEDITT NMODE2(1)=1,$"}, 2, 2, "did you mean $EDITT?", 2, 2, "S", "$"},
      {"... $SYN", {" SSYN NCOMP=1,$"}, 2, 2, "did you mean $SYN?", 2, 2, "S", "$"},
      {"$ lost: a blank takes it",
       {"  START NTYPE=4,$END"},
       2,
       3,
       "did you mean $START?",
       2,
       2,
       " ",
       "$"},
      {"$ lost: it goes in", {" START NTYPE=4,$END"}, 2, 2, "did you mean $START?", 2, 2, "", "$"},
      {"an unknown group one letter off",
       {" $COMPOS NJ=1,$"},
       2,
       2,
       "did you mean $COMPO?",
       2,
       3,
       "COMPOS",
       "COMPO"},
      {"',' read as '.' in a subscript",
       {" $COMPO AMASS(1.1)=60.,$"},
       2,
       15,
       "did you mean '1,1'?",
       2,
       16,
       ".",
       ","},
      {"',' read as '+' in a subscript",
       {" $COMPO STIFF(1+3)=5E5,$"},
       2,
       15,
       "did you mean '1,3'?",
       2,
       16,
       "+",
       ","},
      {"',' read as '+' before NAME=",
       {" $START NTYPE=1+NEWTAP=0,$"},
       2,
       16,
       "did you mean ','?",
       2,
       16,
       "+",
       ","},
      {"',' read as '.' before NAME=",
       {" $COMPO NJ=8.IFOUT=0,$"},
       2,
       13,
       "did you mean ','?",
       2,
       13,
       ".",
       ","},
      {"... before NAME(",
       {" $COMPO AMASS(1,1)=60.AMASS(2,2)=290.,$"},
       2,
       22,
       "did you mean ','?",
       2,
       22,
       ".",
       ","},
      {"... standing alone",
       {" $COMPO NCON=0 .NRIGS=2,$"},
       2,
       16,
       "did you mean ','?",
       2,
       16,
       ".",
       ","},
      {"... at the end of the card",
       {" $COMPO NJ=4.", " IFOUT=0,$"},
       2,
       13,
       "did you mean ','?",
       2,
       13,
       ".",
       ","},
      {"a ',' lost at the end of the card",
       {" $SYN G(4,10)=1", " G(1,5)=-1,$"},
       2,
       16,
       "did you mean ','?",
       2,
       16,
       " ",
       ","},
      {"O for 0 inside a number",
       {" $COMPO AMASS(1,1)=28OO.,$"},
       2,
       20,
       "did you mean '2800.'?",
       2,
       22,
       "OO",
       "00"},
      {"a list with '+' for ','",
       {" $SYN IARANG(1)=1+2+7,$"},
       2,
       17,
       "did you mean '1,2,7'?",
       2,
       18,
       "+2+",
       ",2,"},
  };
  for (const Hint& h : table) {
    SCOPED_TRACE(h.what);
    std::vector<std::string> cards{" T"};
    cards.insert(cards.end(), h.cards.begin(), h.cards.end());
    const Parsed p(cards);
    const auto e = p.errors();
    const diag::Diagnostic* found = nullptr;
    for (const auto& d : e)
      if (d.where.card == h.card && d.where.column == h.column) found = &d;
    ASSERT_NE(found, nullptr) << (e.empty()
                                      ? "no error"
                                      : e[0].message + " at " + std::to_string(e[0].where.column));
    EXPECT_EQ(found->hint, h.hint);
    ASSERT_TRUE(found->fixit);
    EXPECT_EQ(found->fixit->where.card, h.fix_card);
    EXPECT_EQ(found->fixit->where.column, h.fix_column);
    EXPECT_EQ(found->fixit->old_text, h.old_text);
    EXPECT_EQ(found->fixit->new_text, h.new_text);
  }
}

TEST(Hints, ThePrintedFormIsClangs) {
  const Parsed p({" T", " $START NTYPE=1+NEWTAP=0,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  EXPECT_EQ(diag::format(p.errors()[0]),
            "g.deck:2:16: error: expected ',' or '$' after the values of NTYPE, found "
            "'+NEWTAP=0'; did you mean ','?\n"
            "   $START NTYPE=1+NEWTAP=0,$\n"
            "                 ^\n"
            "                 ,\n");
}

TEST(Hints, TheParseGoesOnAsIfTheCardWereRepaired) {
  // One error each, and the groups and items the repaired deck would have.
  const Parsed p({" T", " $START NTYPE=1+NEWTAP=0,", " SEND", " SCOMPO COMNAM=1.00.NJ=4,", " SEND",
                  " START NTYPE=4,$END"});
  EXPECT_EQ(p.errors().size(), 6u);
  ASSERT_EQ(p.input.groups.size(), 3u);
  EXPECT_EQ(p.input.groups[0].name, "START");
  EXPECT_TRUE(p.input.groups[0].closed);
  ASSERT_EQ(p.input.groups[0].items.size(), 2u);
  EXPECT_EQ(p.input.groups[0].items[0].values[0].literal.integer, 1);
  EXPECT_EQ(p.input.groups[0].items[1].name, "NEWTAP");
  EXPECT_EQ(p.input.groups[1].name, "COMPO");
  ASSERT_EQ(p.input.groups[1].items.size(), 2u);
  EXPECT_EQ(p.input.groups[1].items[0].values[0].literal.real, 1.0);
  EXPECT_EQ(p.input.groups[1].items[1].name, "NJ");
  EXPECT_EQ(p.input.groups[2].name, "START");
}

TEST(Hints, NoHintWhereTheRepairIsNotTheOnlyOne) {
  // "1.2.3" is 1.2,3 or 1,2.3: the grammar does not know the type (the deck builder does).
  const Parsed p({" T", " $COMPO AMASS(1,1)=1.2.3,$"});
  ASSERT_EQ(p.errors().size(), 1u);
  EXPECT_TRUE(p.errors()[0].hint.empty());
  EXPECT_FALSE(p.errors()[0].fixit);
  // A word that is no misread of anything: no hint.
  const Parsed q({" T", " $START NTYPE=4 5,$"});
  ASSERT_EQ(q.errors().size(), 1u);
  EXPECT_FALSE(q.errors()[0].fixit);
}

TEST(Repair, ValueLists) {
  using repair::value_list;
  using repair::ValueRules;
  ValueRules any;
  EXPECT_EQ(value_list("1+2+7", any), "1,2,7");
  EXPECT_EQ(value_list("-4+-1+4+-1", any), "-4,-1,4,-1");
  EXPECT_EQ(value_list("28OO.", any), "2800.");
  EXPECT_EQ(value_list("2.82E+05+1", any), "2.82E+05,1");  // the exponent's '+' stays
  EXPECT_EQ(value_list("1.00.2.00.1.00", any), "1.00,2.00,1.00");
  EXPECT_FALSE(value_list("1.2.3.4.", any));  // 1.2,3.4, or 1,2.3,4. ...
  EXPECT_FALSE(value_list("60.", any));       // fine as it stands
  EXPECT_FALSE(value_list("ABC", any));
  ValueRules integer{true};
  integer.may_end_in_comma = true;
  EXPECT_EQ(value_list("1.2.3.4.", integer), "1,2,3,4,");
  EXPECT_EQ(value_list("4.0", integer), "4,0");
  EXPECT_EQ(value_list("4.", integer), "4,");
  ValueRules scalar{true, 1, true};
  EXPECT_EQ(value_list("4.", scalar), "4,");
  EXPECT_FALSE(value_list("8.5", scalar));  // 8,5 would be two values for one
  ValueRules three{false, 3, true};
  EXPECT_EQ(value_list("1.00.2.00.1.00.", three), "1.00,2.00,1.00,");
  EXPECT_FALSE(value_list("1.00.2.00.1.00.", any));  // without the room, two repairs tie
  // A long token is decided without trying every subset of its separators.
  std::string many = "1";
  for (int k = 2; k <= 40; ++k) many += "+" + std::to_string(k);
  std::string expected = many;
  for (char& c : expected)
    if (c == '+') c = ',';
  EXPECT_EQ(value_list(many, any), expected);
}

TEST(Repair, NamesSubscriptsAndDollars) {
  const std::vector<std::string_view> compo = {"COMNAM", "NJ", "ISYMC", "ISYMK", "NRIGS", "NFREE"};
  EXPECT_EQ(repair::one_edit_from("CCMNAM", compo), std::vector<std::string>{"COMNAM"});
  EXPECT_EQ(repair::one_edit_from("NPIGS", compo), std::vector<std::string>{"NRIGS"});
  EXPECT_EQ(repair::one_edit_from("NFREF", compo), std::vector<std::string>{"NFREE"});
  EXPECT_EQ(repair::one_edit_from("ISYMX", compo), (std::vector<std::string>{"ISYMC", "ISYMK"}));
  EXPECT_EQ(repair::one_edit_from("NJJ", compo), std::vector<std::string>{"NJ"});
  EXPECT_TRUE(repair::one_edit_from("NJ", compo).empty());  // itself: no edit
  EXPECT_EQ(repair::did_you_mean({"ISYMC", "ISYMK"}), "did you mean ISYMC or ISYMK?");
  EXPECT_EQ(repair::subscripts("1.1", 2), "1,1");
  EXPECT_EQ(repair::subscripts("1+3", 2), "1,3");
  EXPECT_EQ(repair::subscripts("1O", 1), "10");
  EXPECT_FALSE(repair::subscripts("1.5", 1));  // a second subscript where one is left
  EXPECT_FALSE(repair::subscripts("0.1", 2));  // 0 is no subscript
  EXPECT_EQ(repair::misread_dollar("SEND"), "END");
  EXPECT_EQ(repair::misread_dollar("SSYN"), "SYN");
  EXPECT_FALSE(repair::misread_dollar("STIFF"));
  EXPECT_FALSE(repair::misread_dollar("S"));
  const auto f = repair::fixit({"d", 3, 10, {}}, "1.2.3.4.", "1,2,3,4,");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->where.column, 11);
  EXPECT_EQ(f->old_text, ".2.3.4.");
  EXPECT_EQ(f->new_text, ",2,3,4,");
}

}  // namespace
}  // namespace dynalist::namelist
