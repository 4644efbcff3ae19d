// H-Anim 1.1 files built on Humanoid/Joint ProtoInstances (hanim.md §6.4): the shared reader
// expands them into nodes named after the protos; names, hierarchy, ROUTEs and --fix work on them.
#include "converters/validator/fix.h"

#include "tests/converters/validator/test_util.h"

using namespace hanim;
using namespace hanim::test;

namespace {
const char* kProtoFile = R"X3D(<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'>
<head><component name='H-Anim' level='1'/></head>
<Scene>
<ProtoDeclare name='Joint'>
 <ProtoInterface>
  <field name='name' type='SFString' accessType='inputOutput' value=''/>
  <field name='center' type='SFVec3f' accessType='inputOutput' value='0 0 0'/>
  <field name='rotation' type='SFRotation' accessType='inputOutput' value='0 0 1 0'/>
  <field name='children' type='MFNode' accessType='inputOutput'/>
 </ProtoInterface>
 <ProtoBody><Transform><IS><connect nodeField='center' protoField='center'/><connect nodeField='rotation' protoField='rotation'/><connect nodeField='children' protoField='children'/></IS></Transform></ProtoBody>
</ProtoDeclare>
<ProtoDeclare name='Humanoid'>
 <ProtoInterface>
  <field name='name' type='SFString' accessType='inputOutput' value=''/>
  <field name='version' type='SFString' accessType='inputOutput' value='1.1'/>
  <field name='humanoidBody' type='MFNode' accessType='inputOutput'/>
 </ProtoInterface>
 <ProtoBody><Group><IS><connect nodeField='children' protoField='humanoidBody'/></IS></Group></ProtoBody>
</ProtoDeclare>
<ProtoInstance name='Humanoid' DEF='hanim_Old'>
 <fieldValue name='name' value='Old'/>
 <fieldValue name='humanoidBody'>
  <ProtoInstance name='Joint' DEF='hanim_HumanoidRoot'>
   <fieldValue name='name' value='HumanoidRoot'/>
   <fieldValue name='center' value='0 0.9 0'/>
   <fieldValue name='children'>
    <ProtoInstance name='Joint' DEF='hanim_l_hip'>
     <fieldValue name='name' value='l_hip'/>
     <fieldValue name='center' value='0.1 0.9 0'/>
    </ProtoInstance>
   </fieldValue>
  </ProtoInstance>
 </fieldValue>
</ProtoInstance>
<TimeSensor DEF='T' loop='true'/>
<OrientationInterpolator DEF='I' key='0 1' keyValue='0 1 0 0 0 1 0 1'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='I' toField='set_fraction'/>
<ROUTE fromNode='I' fromField='value_changed' toNode='hanim_HumanoidRoot' toField='rotation'/>
</Scene>
</X3D>
)X3D";
}  // namespace

TEST(ValidatorProto, Hanim11ProtoHumanoid) {
  const std::string text = kProtoFile;
  const auto r = validateText(text, "old.x3d");
  ASSERT_EQ(r.humanoids.size(), 1u);
  EXPECT_EQ(r.humanoids[0].humanoid, std::string("Old"));
  EXPECT_EQ(r.humanoids[0].joints, 2);
  // HumanoidRoot is the 1.x root; l_hip below it is a partial skeleton (no sacroiliac): no parent error
  auto alias = withRule(r, "name.alias");
  ASSERT_EQ(alias.size(), 1u) << dump(r);
  EXPECT_EQ(alias[0].line, lineOf(text, "DEF='hanim_HumanoidRoot'"));
  EXPECT_EQ(countSeverity(r, Severity::Error), 0u) << dump(r);
  EXPECT_TRUE(withRule(r, "loa.undeclared").empty()) << "1.1 humanoids have no loa field";
  EXPECT_TRUE(withRule(r, "version.value").empty())
      << "the proto default 1.1 is not written, and 1.1 is fine for protos";
}

TEST(ValidatorProto, FixRenamesTheFieldValueAndTheRoute) {
  const std::string text = kProtoFile;
  auto scene = x3d::Scene::loadMemory(text, "old.x3d");
  const validate::FixResult fix = validate::fixScene(*scene);
  EXPECT_EQ(fix.renamed, 1);
  EXPECT_EQ(fix.redefined, 1);
  std::string expected = replaceOnce(text, "<fieldValue name='name' value='HumanoidRoot'/>",
                                     "<fieldValue name='name' value='humanoid_root'/>");
  expected = replaceAll(expected, "hanim_HumanoidRoot", "hanim_humanoid_root");  // the DEF and the ROUTE
  EXPECT_TRUE(fix.text == expected) << fix.text;
  EXPECT_EQ(countSeverity(validateText(fix.text), Severity::Warning), 0u);
}
