// The normalised H-Anim view of a scene: an X3D document that holds what the stylesheets map —
// the humanoids with their joint trees, segments and sites, and the TimeSensors and HAnimMotions
// with the clips they give each humanoid — after DEF/USE, prototypes and Inlines are resolved. It
// is written in X3D's own vocabulary (HAnimHumanoid, HAnimJoint, HAnimSegment, HAnimSite,
// TimeSensor, HAnimMotion with their DEF and name fields as written), plus facts in the namespace
// urn:hanim:x3d2ogre (prefix h) that an author would otherwise have to look up:
//
//   h:ref="N"         every element made from a scene node: N identifies that node (1, 2, ...;
//                     a USE'd node appears once per use, with the same N); diagnostics name it
//   h:index="I"       HAnimHumanoid: its position among the humanoids (0-based, document order);
//                     HAnimJoint: its position in its humanoid's joint list (0-based, depth first,
//                     every parent before its children; the converter's joint index)
//   h:via="R1 R2"     HAnimJoint found below a segment or grouping node of its parent joint (not
//                     H-Anim, but drawn by browsers): the h:refs of the nodes on the way down; it
//                     is shown as a child of that joint, as it is in the skeleton
//   h:standard="S"    HAnimJoint whose name is an H-Anim 2.0 name (S = the name) or a known 1.x /
//                     alias name (S = its 2.0 name); absent for other names
//   h:loa="L"         HAnimJoint with h:standard: the lowest LOA (0..4) that contains the joint
//   h:skinned="true"  HAnimHumanoid with a skinCoord and at least one skinCoordIndex (else false)
//   <h:clip humanoid="I" index="C" length="SECONDS" source="TimeSensor|HAnimMotion">
//                     inside a TimeSensor or HAnimMotion: the clip it gives humanoid I, the C-th
//                     (0-based) of that humanoid's clips in document order; length as a 32-bit
//                     float (cycleInterval, or (frames - 1) * frameDuration). A TimeSensor that
//                     drives no joint has no h:clip.
//   <h:clip humanoid="I" index="C" length="1" pose="default"/>
//                     inside a skinned HAnimHumanoid (bound in its binding pose): the converter's
//                     clip of the X3D default pose, after the humanoid's X3D clips
//   <h:drives joint="J" fields="rotation translation scale"/>
//                     inside h:clip: a joint (h:index; -1 = the humanoid itself) and the fields
//                     the clip animates
//
// The converter (converters/x3d2ogre) adds what it computed: the Shapes it turned into triangles
// and their submeshes (docs/x3d2ogre.md "The normalised document"). `x3d2ogre --normalized FILE`
// writes the document.
#pragma once

#include "converters/x3d/animation.h"
#include "converters/x3d/humanoid.h"
#include "converters/x3d/scene.h"

#include <libxml/tree.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace hanim::x3d {

/// The namespace of the h: facts (and of the converter's stylesheet extensions).
inline constexpr const char* kHanimNamespace = "urn:hanim:x3d2ogre";

class NormalizedView {
 public:
  /// Builds the view of `humanoids` (findHumanoids of `scene`) and their `clips` (findClips, indexed
  /// like `humanoids`).
  NormalizedView(const Scene& scene, const std::vector<Humanoid>& humanoids,
                 const std::vector<std::vector<X3dClip>>& clips);
  NormalizedView(NormalizedView&&) noexcept;
  NormalizedView& operator=(NormalizedView&&) noexcept;
  ~NormalizedView();

  xmlDoc* document() const { return doc_.get(); }
  /// The scene's file (as the reader was given it).
  const std::string& sourceFile() const { return source_; }
  /// The document as text (UTF-8, indented).
  std::string text() const;

  /// The scene node an h:ref names, or nullptr (refs out of range, 0).
  const Node* nodeOfRef(size_t ref) const { return ref < nodes_.size() ? nodes_[ref] : nullptr; }
  /// The h:ref of a node, giving it one if it has none.
  size_t refOf(const Node* node);
  /// The elements made from `node` (one per use; empty when the view does not show it).
  const std::vector<xmlNode*>& elementsOf(const Node* node) const;
  /// The HAnimHumanoid element of humanoid `index`.
  xmlNode* humanoidElement(size_t index) const { return humanoids_.at(index); }

  /// A new element named `name` (namespace h when `hanimNamespace`) appended to `parent`, made
  /// from `node` when it is not null (h:ref and DEF set, and recorded for elementsOf).
  xmlNode* addElement(xmlNode* parent, const char* name, const Node* node = nullptr, bool hanimNamespace = false);
  /// Sets attribute `name` (an h: attribute when `hanimNamespace`).
  void setAttribute(xmlNode* element, const char* name, const std::string& value, bool hanimNamespace = false);

 private:
  struct DocFree {
    void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
  };
  std::unique_ptr<xmlDoc, DocFree> doc_;
  xmlNs* ns_ = nullptr;
  std::string source_;
  std::vector<const Node*> nodes_{nullptr};  // index = h:ref
  std::map<const Node*, size_t> refs_;
  std::map<const Node*, std::vector<xmlNode*>> elements_;
  std::vector<xmlNode*> humanoids_;

  void addHumanoid(xmlNode* scene, const Humanoid& h, size_t index, size_t clipCount);
  void addJoint(xmlNode* parent, const Humanoid& h, size_t joint);
  void addClip(xmlNode* parent, const X3dClip& clip, size_t humanoid, size_t index);
};

}  // namespace hanim::x3d
