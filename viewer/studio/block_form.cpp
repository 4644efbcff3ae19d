#include "viewer/studio/block_form.h"

#include "pha/edit/body_parts.h"
#include "pha/edit/program_edits.h"
#include "pha/edit/program_layout.h"
#include "pha/parser.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace hanim::studio {

using pha::edit::ElementPath;
using pha::edit::ProgramDocument;

BlockForm::BlockForm(pha::edit::EditSession& session, Apply apply, QWidget* parent)
    : QWidget(parent), session_(session), apply_(std::move(apply)) {
  setObjectName("blockForm");
  auto* v = new QVBoxLayout(this);
  title_ = new QLabel(this);
  title_->setObjectName("formTitle");
  QFont f = title_->font();
  f.setBold(true);
  title_->setFont(f);
  v->addWidget(title_);
  form_ = new QFormLayout();
  v->addLayout(form_);
  v->addStretch(1);
}

void BlockForm::clear() {
  // an edit made from one of the form's own fields rebuilds the form from inside that field's
  // signal: the old fields are deleted once control returns to the event loop
  while (form_->rowCount() > 0) {
    const QFormLayout::TakeRowResult row = form_->takeRow(0);
    for (QLayoutItem* item : {row.labelItem, row.fieldItem}) {
      if (!item) continue;
      if (QWidget* w = item->widget()) {
        w->hide();
        w->setObjectName(QString());  // not found by name while it waits to be deleted
        w->deleteLater();
      }
      delete item;
    }
  }
}

void BlockForm::show(const ElementPath& path, const ElementPath& procedure) {
  clear();
  path_ = path;
  procedure_ = procedure;
  const ProgramDocument& d = session_.document();
  const pha::edit::OutlineElement* e = path.empty() ? nullptr : d.element(path);
  if (!e) {
    path_.clear();
    title_->setText("procedure " + QString::fromStdString(d.attribute(procedure, "name").value_or("")));
    if (d.element(procedure)) addParams();
    return;
  }
  title_->setText(QString::fromStdString(e->name));
  if (e->name == "call") {
    addCallFields();
    addArgs();
  } else if (e->name == "parallel") {
    addText("duration", "duration (ticks)");
    auto* eq = new QPushButton("Equalise branches", this);
    eq->setObjectName("equalise");
    form_->addRow("", eq);
    connect(eq, &QPushButton::clicked, this, [this] {
      const ElementPath p = path_;
      apply_([p](ProgramDocument& doc) { pha::edit::equaliseBranches(doc, p); });
    });
  } else if (e->name == "sequence") {
    addJoints();
    addText("duration", "duration (ticks)");
  } else if (e->name == "repeat") {
    addText("count", "count");
    addText("var", "variable");
  } else if (e->name == "if") {
    addText("test", "test");
  } else if (e->name == "let") {
    addText("name", "name");
    addText("value", "value");
  } else if (e->name == "param") {
    addText("name", "name");
    addText("default", "default");
  } else {
    for (const auto& a : e->attributes) addText(a.name.c_str(), QString::fromStdString(a.name));
  }
}

void BlockForm::addText(const char* attribute, const QString& label) {
  auto* edit =
      new QLineEdit(QString::fromStdString(session_.document().attribute(path_, attribute).value_or("")), this);
  edit->setObjectName(QString("field_") + attribute);
  form_->addRow(label, edit);
  const std::string attr = attribute;
  connect(edit, &QLineEdit::editingFinished, this, [this, edit, attr] {
    const std::string v = edit->text().toStdString();
    if (session_.document().attribute(path_, attr).value_or("") == v) return;
    const ElementPath p = path_;
    apply_([p, attr, v](ProgramDocument& doc) {
      if (v.empty())
        doc.removeAttribute(p, attr, "clear " + attr);
      else
        doc.setAttribute(p, attr, v, "change " + attr);
    });
  });
}

void BlockForm::addCallFields() {
  const ProgramDocument& d = session_.document();
  const auto [line, column] = d.placeOf(path_);
  const std::optional<double> automaticSeconds = session_.automaticTransition(line, column);
  addText("name", "name");
  const std::string dur = d.attribute(path_, "duration").value_or("");
  const auto durValue = pha::parseDouble(dur);
  if (durValue && dur.find('{') == std::string::npos) {
    auto* spin = new QDoubleSpinBox(this);
    spin->setObjectName("field_duration");
    spin->setDecimals(4);
    spin->setRange(0.25, 1e6);
    spin->setSingleStep(0.25);
    spin->setValue(*durValue);
    spin->setKeyboardTracking(false);
    form_->addRow("duration (ticks)", spin);
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
      const ElementPath p = path_;
      apply_([p, v](ProgramDocument& doc) { pha::edit::setDuration(doc, p, v); });
    });
  } else {
    addText("duration", "duration (ticks)");
  }
  const std::string rep = d.attribute(path_, "repeat").value_or("1");
  if (rep.find('{') == std::string::npos) {
    auto* spin = new QSpinBox(this);
    spin->setObjectName("field_repeat");
    spin->setRange(1, 1000000);
    spin->setValue(int(pha::parseCount(rep).value_or(1)));
    spin->setKeyboardTracking(false);
    form_->addRow("repeat", spin);
    connect(spin, qOverload<int>(&QSpinBox::valueChanged), this, [this](int v) {
      const ElementPath p = path_;
      apply_([p, v](ProgramDocument& doc) { pha::edit::setRepeat(doc, p, uint64_t(v)); });
    });
  } else {
    addText("repeat", "repeat");
  }
  // the transition into what follows (R4.8): automatic (R4.10), or a length in ticks
  const auto tr = d.attribute(path_, "transition");
  auto* automatic = new QCheckBox(
      automaticSeconds ? QString("automatic (%1 s)").arg(*automaticSeconds, 0, 'g', 3) : QString("automatic"), this);
  automatic->setObjectName("automaticTransition");
  automatic->setChecked(!tr);
  auto* length = new QDoubleSpinBox(this);
  length->setObjectName("field_transition");
  length->setDecimals(4);
  length->setRange(0, 1e6);
  length->setSingleStep(0.25);
  length->setValue(tr ? pha::parseDouble(*tr).value_or(0) : 0);
  length->setEnabled(bool(tr));
  length->setKeyboardTracking(false);
  form_->addRow("transition", automatic);
  form_->addRow("transition (ticks)", length);
  connect(automatic, &QCheckBox::toggled, this, [this, length](bool on) {
    const ElementPath p = path_;
    const double v = length->value();
    apply_([p, on, v](ProgramDocument& doc) {
      pha::edit::setTransition(doc, p, on ? std::nullopt : std::optional<double>(v));
    });
  });
  connect(length, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
    const ElementPath p = path_;
    apply_([p, v](ProgramDocument& doc) { pha::edit::setTransition(doc, p, v); });
  });
  // a branch of a parallel names its body part
  if (path_.size() >= 2) {
    const ElementPath parent(path_.begin(), path_.end() - 1);
    if (const auto* pe = d.element(parent); pe && pe->name == "parallel") addJoints();
  }
}

void BlockForm::addJoints() {
  auto* combo = new QComboBox(this);
  combo->setObjectName("jointsPreset");
  combo->setEditable(true);
  combo->addItem("whole body", QString());
  for (const pha::edit::BodyPart& b : pha::edit::bodyParts())
    combo->addItem(QString::fromStdString(b.name), QString::fromStdString(b.joints));
  const std::string joints = session_.document().attribute(path_, "joints").value_or("");
  const QString lane = QString::fromStdString(pha::edit::laneName(joints));
  const int at = combo->findText(lane);
  if (at >= 0)
    combo->setCurrentIndex(at);
  else
    combo->setEditText(QString::fromStdString(joints));
  form_->addRow("body part", combo);
  auto commit = [this, combo] {
    const int i = combo->findText(combo->currentText());
    const std::string joints = (i >= 0 ? combo->itemData(i).toString() : combo->currentText()).toStdString();
    if (session_.document().attribute(path_, "joints").value_or("") == joints) return;
    const ElementPath p = path_;
    apply_([p, joints](ProgramDocument& doc) { pha::edit::setJoints(doc, p, joints); });
  };
  connect(combo, qOverload<int>(&QComboBox::activated), this, commit);
}

void BlockForm::addArgs() {
  // the callee's params, from the library (its own module's procedures included)
  const std::string callee = session_.document().attribute(path_, "name").value_or("");
  const pha::edit::LibraryProcedure* proc = nullptr;
  for (const pha::edit::LibraryProcedure& p : session_.library().procedures)
    if (p.qualified() == callee || (p.module == session_.moduleName() && p.name == callee)) proc = &p;
  if (!proc || proc->params.empty()) return;
  const ProgramDocument& d = session_.document();
  const pha::edit::OutlineElement* call = d.element(path_);
  for (const std::string& name : proc->params) {
    std::optional<uint32_t> argIndex;
    for (uint32_t i = 0; i < call->children.size(); ++i) {
      ElementPath a = path_;
      a.push_back(i);
      if (d.element(a)->name == "arg" && d.attribute(a, "name") == name) argIndex = i;
    }
    QString value;
    if (argIndex) {
      ElementPath a = path_;
      a.push_back(*argIndex);
      value = QString::fromStdString(d.attribute(a, "value").value_or(""));
    }
    auto* edit = new QLineEdit(value, this);
    edit->setObjectName(QString::fromStdString("arg_" + name));
    edit->setPlaceholderText("default");
    form_->addRow(QString::fromStdString("arg " + name), edit);
    connect(edit, &QLineEdit::editingFinished, this, [this, edit, name, argIndex] {
      const std::string v = edit->text().toStdString();
      const ElementPath p = path_;
      apply_([p, v, name, argIndex](ProgramDocument& doc) {
        ElementPath a = p;
        if (argIndex) {
          a.push_back(*argIndex);
          if (v.empty())
            doc.removeElement(a, "clear arg " + name);
          else
            doc.setAttribute(a, "value", v, "arg " + name);
        } else if (!v.empty()) {
          doc.insertElement(p, 0,
                            "<arg name=\"" + pha::edit::escapeAttribute(name, '"') + "\" value=\"" +
                                pha::edit::escapeAttribute(v, '"') + "\"/>",
                            "arg " + name);
        }
      });
    });
  }
}

void BlockForm::addParams() {
  const ProgramDocument& d = session_.document();
  const pha::edit::OutlineElement* proc = d.element(procedure_);
  for (uint32_t i = 0; i < proc->children.size(); ++i) {
    ElementPath p = procedure_;
    p.push_back(i);
    if (d.element(p)->name != "param") continue;
    const std::string name = d.attribute(p, "name").value_or("");
    auto* edit = new QLineEdit(QString::fromStdString(d.attribute(p, "default").value_or("")), this);
    edit->setObjectName(QString::fromStdString("param_" + name));
    edit->setPlaceholderText("required");
    form_->addRow(QString::fromStdString("param " + name), edit);
    connect(edit, &QLineEdit::editingFinished, this, [this, edit, p, name] {
      const std::string v = edit->text().toStdString();
      if (session_.document().attribute(p, "default").value_or("") == v) return;
      apply_([p, v, name](ProgramDocument& doc) {
        if (v.empty())
          doc.removeAttribute(p, "default", "param " + name + " required");
        else
          doc.setAttribute(p, "default", v, "param " + name + " default");
      });
    });
  }
}

}  // namespace hanim::studio
