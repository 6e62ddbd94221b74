// Tables of the parameter panel for a chain given link by link (α, β, γ left and right of each
// oscillator, Eq. 7) or dimensionally (m_i, k_i, k'_i, c_i of Eq. 6). Cells keep the exact
// doubles they were given; a cell that does not parse holds NaN, which validate() reports.
#pragma once

#include <QTableWidget>
#include <vector>

#include "chainlab/model/model.hpp"

namespace chainlab::ui {

class ChainTable : public QTableWidget {
    Q_OBJECT
  public:
    enum class Kind { Links, Dimensional };
    // fieldPrefix: the validate() field names of the columns, e.g. "chain.links.alpha_left".
    explicit ChainTable(Kind kind, QWidget* parent = nullptr);

    void setRowCountKeeping(std::size_t n);  // new rows copy the last one
    void setLinks(const Chain& chain);
    Chain links() const;
    void setDimensional(const DimensionalChain& d);
    DimensionalChain dimensional(double g) const;
    // Marks the cells named by problems ("chain.links.alpha_left[2]"); returns the messages of
    // this table's problems.
    QStringList markProblems(const std::vector<Problem>& problems);

  signals:
    void edited();

  private:
    std::vector<double> column(int c) const;
    void setColumn(int c, const std::vector<double>& values);
    Kind kind_;
    QStringList fields_;
    bool filling_ = false;
};

}  // namespace chainlab::ui
