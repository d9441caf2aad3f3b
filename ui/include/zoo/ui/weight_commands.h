#pragma once
// The undo step of a weight edit (a brush stroke, a Weights-menu tool, an import): the changed vertices'
// influences before and after (K columns each), or, when the edit changes K (Limit Total), all weights before
// and after. The first redo() does nothing: the edit was already applied while it was made (the stroke's dabs).
#include <QUndoCommand>
#include <optional>
#include <vector>

#include "zoo/skin_weights.h"

namespace zoo::ui {

class Document;

class ChangeWeights : public QUndoCommand {
 public:
  /// Rows of `vertices` from `before` and `after` (both #V by the same K).
  ChangeWeights(Document* doc, const QString& text, std::vector<int> vertices, const SkinWeights& before,
                const SkinWeights& after, bool applied);
  /// Everything (K differs).
  ChangeWeights(Document* doc, const QString& text, SkinWeights before, SkinWeights after, bool applied);
  void redo() override;
  void undo() override;
  /// How many vertices the step changes.
  int vertex_count() const { return full_before_ ? full_before_->vertex_count() : static_cast<int>(vertices_.size()); }

 private:
  Document* doc_;
  bool skip_redo_;
  std::vector<int> vertices_;
  Eigen::MatrixXi bones_before_, bones_after_;
  Eigen::MatrixXd weights_before_, weights_after_;
  std::optional<SkinWeights> full_before_, full_after_;
};

}  // namespace zoo::ui
