#include "cli/expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.h"

namespace ruleta::cli {
namespace {

TEST(Expression, EvaluatesWithAliases) {
  Expression e("x + 2*x2 + x3^2", point_variables(3), "EXPR");
  const double v[] = {1.0, 2.0, 3.0};
  EXPECT_DOUBLE_EQ(e(v), 1.0 + 4.0 + 9.0);
  Expression copy(e);
  const double w[] = {0.0, 0.0, 1.0};
  EXPECT_DOUBLE_EQ(copy(w), 1.0);
  EXPECT_DOUBLE_EQ(e(v), 14.0);  // the copy has its own variable slots
}

TEST(Expression, RejectsUnknownVariableWithItsName) {
  try {
    Expression e("x + y", point_variables(1), "--pdf");
    FAIL() << "accepted an unknown variable";
  } catch (const UsageError& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("--pdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'y'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("position 5"), std::string::npos) << msg;
  }
}

TEST(Expression, ListsTheVariablesOnePerDimension) {
  try {
    Expression e("x*y", point_variables(2), "EXPR");
    FAIL() << "accepted an unknown variable";
  } catch (const UsageError& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("(variables here: x1 (or x), x2)"), std::string::npos) << msg;
  }
}

// muparser evaluates "a, b" as two results (and a ternary after such a comma to garbage): a
// formula is one expression, while commas inside function arguments stay.
TEST(Expression, RejectsSeveralCommaSeparatedExpressions) {
  const std::vector<std::vector<std::string>> slots = {{"x1", "x"}, {"x2"}};
  for (const char* text : {"x1, x2", "x1*x2 > 0.25, ? 1 : 0", "1, 2, 3"}) {
    try {
      Expression e(text, slots, "EXPR");
      ADD_FAILURE() << text << " accepted";
    } catch (const UsageError& err) {
      EXPECT_NE(std::string(err.what()).find("comma-separated parts"), std::string::npos)
          << err.what();
    }
  }
  const double v[] = {0.25, 0.5};
  EXPECT_EQ(Expression("min(x1, x2) + max(x1, x2, 1)", slots, "EXPR")(v), 1.25);
}

TEST(Expression, RejectsSyntaxErrorsAndEmptyText) {
  EXPECT_THROW(Expression("x +* 2", point_variables(1), "EXPR"), UsageError);
  EXPECT_THROW(Expression("sin(x", point_variables(1), "EXPR"), UsageError);
  EXPECT_THROW(Expression("   ", point_variables(1), "EXPR"), UsageError);
}

// A number as expression text that reads back to the same double: "(-0.5)", "17592186044416".
std::string literal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return v < 0 ? "(" + std::string(buf) + ")" : std::string(buf);
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Every binary operator means the same whether its operands are constants (which muparser folds
// while parsing) or variables (evaluated per point): 'A op B' = 'x op B' = 'A op y' = 'x op y',
// bit for bit. For the comparisons and logical operators the value is also C's: a != 0 is true.
TEST(Expression, OperatorsMeanTheSameForConstantAndVariableOperands) {
  const char* operators[] = {"+", "-", "*", "/", "^", "<", ">", "<=", ">=", "==", "!=", "&&", "||"};
  const double values[] = {0.0,
                           0.5,
                           -0.5,
                           1.0,
                           -1.0,
                           2.0,
                           3.0,
                           0.25,
                           17592186044416.0 /* 2^44 */,
                           -17592186044416.0,
                           1e300,
                           -1e300,
                           1e-300,
                           4294967296.5};
  std::vector<std::vector<std::string>> slots = {{"x"}, {"y"}};
  int checked = 0;
  for (const char* op : operators)
    for (double a : values)
      for (double b : values) {
        const std::string A = literal(a), B = literal(b), o = std::string(" ") + op + " ";
        const double xy[] = {a, b};
        const double constant = Expression(A + o + B, slots, "EXPR")(xy);
        const double left = Expression("x" + o + B, slots, "EXPR")(xy);
        const double right = Expression(A + o + "y", slots, "EXPR")(xy);
        const double both = Expression("x" + o + "y", slots, "EXPR")(xy);
        const std::string text = A + o + B;
        EXPECT_TRUE(same(constant, both))
            << text << ": " << constant << " folded, " << both << " evaluated";
        EXPECT_TRUE(same(left, both)) << text << " with x: " << left << " against " << both;
        EXPECT_TRUE(same(right, both)) << text << " with y: " << right << " against " << both;
        const std::string ops(op);
        const double truth = ops == "&&"   ? (a != 0.0 && b != 0.0)
                             : ops == "||" ? (a != 0.0 || b != 0.0)
                             : ops == "<"  ? a < b
                             : ops == "==" ? a == b
                                           : both;
        EXPECT_TRUE(same(both, truth))
            << text;  // C's meaning, for the logical and two comparison operators
        ++checked;
      }
  EXPECT_EQ(checked, 13 * 14 * 14);
}

// The ternary operator and nested logic: a constant condition is true when nonzero, like a
// variable one, and operands of && and || that are themselves folded subexpressions too.
TEST(Expression, ConditionsAndNestedLogicFoldAsTheyEvaluate) {
  std::vector<std::vector<std::string>> slots = {{"x"}};
  const double half[] = {0.5};
  EXPECT_EQ(Expression("0.5 ? 2 : 3", slots, "EXPR")(half), 2.0);
  EXPECT_EQ(Expression("x ? 2 : 3", slots, "EXPR")(half), 2.0);
  EXPECT_EQ(Expression("0.5 && 1", slots, "EXPR")(half), 1.0);
  EXPECT_EQ(Expression("0.5 || 0", slots, "EXPR")(half), 1.0);
  EXPECT_EQ(Expression("(0*x+0.5) && 1", slots, "EXPR")(half), 1.0);
  EXPECT_EQ(Expression("2^44 || 4", slots, "EXPR")(half), 1.0);
  EXPECT_EQ(Expression("(0.25 + 0.25) && (3 < 4) && x", slots, "EXPR")(half), 1.0);
  EXPECT_EQ(Expression("(1 - 0.75) || 0 ? 7 : 8", slots, "EXPR")(half), 7.0);
  EXPECT_EQ(Expression("(x < 0.6) && 0.1 ? 1 : 2", slots, "EXPR")(half), 1.0);
}

}  // namespace
}  // namespace ruleta::cli
