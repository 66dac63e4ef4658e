<?xml version="1.0" encoding="UTF-8"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="autoReverse">
        <boolean>true</boolean>
      </field>
      <field name="comment">
        <string>Long body, ten legs; a wave of steps runs along it.</string>
      </field>
      <field name="friction">
        <double>0.03</double>
      </field>
      <field name="gravity">
        <double>0.05</double>
      </field>
      <field name="gravityDirection">
        <int>1</int>
      </field>
      <field name="height">
        <int>105</int>
      </field>
      <field name="metadata">
        <object id="Metadata#1" type="com.sodaplay.soda.constructor2.model.Metadata">
          <field name="pairs">
            <list class="java.util.Vector" />
          </field>
        </object>
      </field>
      <field name="name">
        <string>Caterpillar</string>
      </field>
      <field name="nodes">
        <list class="java.util.Vector">
          <object id="Mass#1" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>50.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#2" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>70.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#3" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>90.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#4" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>110.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#5" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>130.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#6" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>150.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#7" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>170.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#8" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>190.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#9" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>210.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#10" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>230.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#11" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>250.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#12" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>270.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#13" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>290.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#14" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>310.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#15" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>330.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#16" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>350.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#17" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>370.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#18" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>390.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#19" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>410.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#20" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>430.0</double>
            </field>
            <field name="y">
              <double>35.0</double>
            </field>
          </object>
          <object id="Mass#21" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>50.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#22" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>70.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#23" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>90.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#24" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>110.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#25" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>130.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#26" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>150.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#27" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>170.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#28" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>190.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#29" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>210.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#30" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>230.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#31" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>250.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#32" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>270.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#33" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>290.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#34" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>310.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#35" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>330.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#36" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>350.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#37" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>370.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#38" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>390.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#39" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>410.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#40" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>430.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#41" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>446.0</double>
            </field>
            <field name="y">
              <double>55.0</double>
            </field>
          </object>
          <object id="Mass#42" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>60.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#43" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>100.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#44" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>140.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#45" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>180.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#46" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>220.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#47" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>260.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#48" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>300.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#49" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>340.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#50" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>380.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#51" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>420.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springs">
        <list class="java.util.Vector">
          <object id="Spring#1" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#2" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#3" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#4" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#5" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#3" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#6" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#7" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#8" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#9" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#4" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#10" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#11" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#12" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#13" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#14" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#15" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#16" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#17" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#18" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#19" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#20" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#21" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#22" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#23" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#24" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#25" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#26" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#27" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#28" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#29" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#30" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#31" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#29" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#32" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#33" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#34" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#29" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#35" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#30" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#36" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#29" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#37" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#38" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#30" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#39" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#31" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#40" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#30" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#41" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#42" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#31" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#43" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#32" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#44" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#31" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#45" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#46" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#32" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#47" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#33" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#48" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#32" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#49" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#50" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#33" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#51" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#34" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#52" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#33" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#53" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#54" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#34" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#55" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#35" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#56" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#34" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#57" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#58" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#35" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#59" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#36" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#60" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#35" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#61" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#62" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#36" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#63" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#37" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#64" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#36" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#65" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#66" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#37" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#67" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#38" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#68" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#37" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#69" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#70" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#38" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#71" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#39" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#72" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#38" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#73" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#74" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#39" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#75" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#40" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#76" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#39" />
            </field>
            <field name="restLength">
              <double>28.284271247461902</double>
            </field>
          </object>
          <object id="Spring#77" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#40" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#78" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#79" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#80" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#81" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#82" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#83" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#26" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#84" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#27" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#85" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#28" />
            </field>
            <field name="b">
              <ref refid="Mass#29" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#86" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#29" />
            </field>
            <field name="b">
              <ref refid="Mass#30" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#87" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#30" />
            </field>
            <field name="b">
              <ref refid="Mass#31" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#88" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#31" />
            </field>
            <field name="b">
              <ref refid="Mass#32" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#89" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#32" />
            </field>
            <field name="b">
              <ref refid="Mass#33" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#90" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#33" />
            </field>
            <field name="b">
              <ref refid="Mass#34" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#91" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#34" />
            </field>
            <field name="b">
              <ref refid="Mass#35" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#92" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#35" />
            </field>
            <field name="b">
              <ref refid="Mass#36" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#93" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#36" />
            </field>
            <field name="b">
              <ref refid="Mass#37" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#94" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#37" />
            </field>
            <field name="b">
              <ref refid="Mass#38" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#95" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#38" />
            </field>
            <field name="b">
              <ref refid="Mass#39" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#96" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#39" />
            </field>
            <field name="b">
              <ref refid="Mass#40" />
            </field>
            <field name="restLength">
              <double>20.0</double>
            </field>
          </object>
          <object id="Spring#97" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#41" />
            </field>
            <field name="restLength">
              <double>25.612496949731394</double>
            </field>
          </object>
          <object id="Spring#98" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#40" />
            </field>
            <field name="b">
              <ref refid="Mass#41" />
            </field>
            <field name="restLength">
              <double>16.0</double>
            </field>
          </object>
          <object id="Muscle#1" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#42" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#2" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#42" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#3" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#43" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#4" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#43" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#5" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#44" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#6" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#44" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#7" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#45" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#8" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#45" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#9" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#46" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#10" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#46" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#11" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#47" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#12" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#47" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#13" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#48" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#14" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#48" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#15" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#49" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#16" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#49" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#17" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#50" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#18" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#50" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#19" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#51" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
          <object id="Muscle#20" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="amplitude">
              <double>0.7</double>
            </field>
            <field name="b">
              <ref refid="Mass#51" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>36.40054944640259</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springyness">
        <double>0.45</double>
      </field>
      <field name="surfaceFriction">
        <double>0.1</double>
      </field>
      <field name="surfaceReflection">
        <double>-0.75</double>
      </field>
      <field name="wave">
        <object id="Wave#1" type="com.sodaplay.soda.constructor2.model.Wave">
          <field name="amplitude">
            <double>0.4</double>
          </field>
          <field name="direction">
            <string>forward</string>
          </field>
          <field name="phase">
            <double>0.0</double>
          </field>
          <field name="speed">
            <double>0.01</double>
          </field>
        </object>
      </field>
      <field name="width">
        <int>496</int>
      </field>
    </object>
  </field>
</object>
