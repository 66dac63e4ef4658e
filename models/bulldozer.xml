<?xml version="1.0" encoding="UTF-8"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="autoReverse">
        <boolean>true</boolean>
      </field>
      <field name="comment">
        <string>A heavy braced block on eight short legs, plough first; slow, but hard to shift.</string>
      </field>
      <field name="friction">
        <double>0.02</double>
      </field>
      <field name="gravity">
        <double>0.05</double>
      </field>
      <field name="gravityDirection">
        <int>1</int>
      </field>
      <field name="height">
        <int>160</int>
      </field>
      <field name="metadata">
        <object id="Metadata#1" type="com.sodaplay.soda.constructor2.model.Metadata">
          <field name="pairs">
            <list class="java.util.Vector" />
          </field>
        </object>
      </field>
      <field name="name">
        <string>Bulldozer</string>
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
              <double>110.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>135.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>160.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>185.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>210.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>235.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>260.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>285.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>310.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>335.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>360.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>385.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>410.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>435.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>460.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>485.0</double>
            </field>
            <field name="y">
              <double>20.0</double>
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
              <double>110.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>135.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>160.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>185.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>210.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>235.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>260.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>285.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>310.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>335.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>360.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>385.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>410.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>435.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>460.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>485.0</double>
            </field>
            <field name="y">
              <double>38.0</double>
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
              <double>110.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>135.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>160.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>185.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>210.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>235.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>260.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>285.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>310.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>335.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>360.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>385.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>410.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>435.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>460.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>485.0</double>
            </field>
            <field name="y">
              <double>56.0</double>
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
              <double>110.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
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
              <double>135.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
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
              <double>160.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#52" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>185.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#53" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#54" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>235.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#55" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#56" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>285.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#57" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#58" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>335.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#59" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>360.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#60" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>385.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#61" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#62" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>435.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#63" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>460.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#64" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>485.0</double>
            </field>
            <field name="y">
              <double>74.0</double>
            </field>
          </object>
          <object id="Mass#65" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#66" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>135.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#67" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>160.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#68" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>185.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#69" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#70" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>235.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#71" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#72" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>285.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#73" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#74" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>335.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#75" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>360.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#76" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>385.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#77" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#78" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>435.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#79" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>460.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#80" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>485.0</double>
            </field>
            <field name="y">
              <double>92.0</double>
            </field>
          </object>
          <object id="Mass#81" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#82" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>135.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#83" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>160.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#84" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>185.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#85" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#86" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>235.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#87" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#88" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>285.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#89" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#90" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>335.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#91" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>360.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#92" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>385.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#93" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#94" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>435.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#95" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>460.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#96" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>485.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#97" type="com.sodaplay.soda.constructor2.model.Mass">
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
              <double>8.0</double>
            </field>
          </object>
          <object id="Mass#98" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>65.0</double>
            </field>
            <field name="y">
              <double>18.0</double>
            </field>
          </object>
          <object id="Mass#99" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>80.0</double>
            </field>
            <field name="y">
              <double>52.0</double>
            </field>
          </object>
          <object id="Mass#100" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>95.0</double>
            </field>
            <field name="y">
              <double>110.0</double>
            </field>
          </object>
          <object id="Mass#101" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>122.5</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#102" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>172.5</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#103" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>222.5</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#104" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>272.5</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#105" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>322.5</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#106" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>372.5</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#107" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>422.5</double>
            </field>
            <field name="y">
              <double>0.0</double>
            </field>
          </object>
          <object id="Mass#108" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx">
              <double>0.0</double>
            </field>
            <field name="vy">
              <double>0.0</double>
            </field>
            <field name="x">
              <double>472.5</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#2" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#3" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#4" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#6" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#7" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#8" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#10" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#11" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#12" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#14" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#15" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#16" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#18" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#19" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#20" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#22" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#23" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#24" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#26" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#27" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#28" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#30" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#31" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#32" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#34" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#35" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#36" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#38" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#39" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#40" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#42" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#43" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#44" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#46" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#47" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#29" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#48" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#50" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#29" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#51" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#30" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#52" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#29" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#54" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#30" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#55" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#31" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#56" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#30" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#58" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#31" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#59" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#32" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#60" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#31" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#61" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#32" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#62" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#63" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#33" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#64" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#34" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#65" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#33" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#66" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#67" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#34" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#68" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#35" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#69" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#34" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#70" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#71" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#35" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#72" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#36" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#73" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#35" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#74" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#75" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#36" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#76" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#37" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#77" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="b">
              <ref refid="Mass#36" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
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
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#79" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="b">
              <ref refid="Mass#37" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#80" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="b">
              <ref refid="Mass#38" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#81" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="b">
              <ref refid="Mass#37" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#82" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#83" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="b">
              <ref refid="Mass#38" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#84" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="b">
              <ref refid="Mass#39" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#85" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="b">
              <ref refid="Mass#38" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#86" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#87" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="b">
              <ref refid="Mass#39" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#88" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="b">
              <ref refid="Mass#40" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#89" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="b">
              <ref refid="Mass#39" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#90" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#91" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="b">
              <ref refid="Mass#40" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#92" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="b">
              <ref refid="Mass#41" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#93" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="b">
              <ref refid="Mass#40" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#94" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#95" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="b">
              <ref refid="Mass#41" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#96" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="b">
              <ref refid="Mass#42" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#97" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#26" />
            </field>
            <field name="b">
              <ref refid="Mass#41" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#98" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#26" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#99" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#26" />
            </field>
            <field name="b">
              <ref refid="Mass#42" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#100" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#26" />
            </field>
            <field name="b">
              <ref refid="Mass#43" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#101" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#27" />
            </field>
            <field name="b">
              <ref refid="Mass#42" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#102" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#27" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#103" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#27" />
            </field>
            <field name="b">
              <ref refid="Mass#43" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#104" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#27" />
            </field>
            <field name="b">
              <ref refid="Mass#44" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#105" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#28" />
            </field>
            <field name="b">
              <ref refid="Mass#43" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#106" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#28" />
            </field>
            <field name="b">
              <ref refid="Mass#29" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#107" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#28" />
            </field>
            <field name="b">
              <ref refid="Mass#44" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#108" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#28" />
            </field>
            <field name="b">
              <ref refid="Mass#45" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#109" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#29" />
            </field>
            <field name="b">
              <ref refid="Mass#44" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#110" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#29" />
            </field>
            <field name="b">
              <ref refid="Mass#30" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#111" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#29" />
            </field>
            <field name="b">
              <ref refid="Mass#45" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#112" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#29" />
            </field>
            <field name="b">
              <ref refid="Mass#46" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#113" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#30" />
            </field>
            <field name="b">
              <ref refid="Mass#45" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#114" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#30" />
            </field>
            <field name="b">
              <ref refid="Mass#31" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#115" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#30" />
            </field>
            <field name="b">
              <ref refid="Mass#46" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#116" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#30" />
            </field>
            <field name="b">
              <ref refid="Mass#47" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#117" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#31" />
            </field>
            <field name="b">
              <ref refid="Mass#46" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#118" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#31" />
            </field>
            <field name="b">
              <ref refid="Mass#32" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#119" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#31" />
            </field>
            <field name="b">
              <ref refid="Mass#47" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#120" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#31" />
            </field>
            <field name="b">
              <ref refid="Mass#48" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#121" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#32" />
            </field>
            <field name="b">
              <ref refid="Mass#47" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#122" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#32" />
            </field>
            <field name="b">
              <ref refid="Mass#48" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#123" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#33" />
            </field>
            <field name="b">
              <ref refid="Mass#34" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#124" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#33" />
            </field>
            <field name="b">
              <ref refid="Mass#49" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#125" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#33" />
            </field>
            <field name="b">
              <ref refid="Mass#50" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#126" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#34" />
            </field>
            <field name="b">
              <ref refid="Mass#49" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#127" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#34" />
            </field>
            <field name="b">
              <ref refid="Mass#35" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#128" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#34" />
            </field>
            <field name="b">
              <ref refid="Mass#50" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#129" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#34" />
            </field>
            <field name="b">
              <ref refid="Mass#51" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#130" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#35" />
            </field>
            <field name="b">
              <ref refid="Mass#50" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#131" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#35" />
            </field>
            <field name="b">
              <ref refid="Mass#36" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#132" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#35" />
            </field>
            <field name="b">
              <ref refid="Mass#51" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#133" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#35" />
            </field>
            <field name="b">
              <ref refid="Mass#52" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#134" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#36" />
            </field>
            <field name="b">
              <ref refid="Mass#51" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#135" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#36" />
            </field>
            <field name="b">
              <ref refid="Mass#37" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#136" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#36" />
            </field>
            <field name="b">
              <ref refid="Mass#52" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#137" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#36" />
            </field>
            <field name="b">
              <ref refid="Mass#53" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#138" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#37" />
            </field>
            <field name="b">
              <ref refid="Mass#52" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#139" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#37" />
            </field>
            <field name="b">
              <ref refid="Mass#38" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#140" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#37" />
            </field>
            <field name="b">
              <ref refid="Mass#53" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#141" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#37" />
            </field>
            <field name="b">
              <ref refid="Mass#54" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#142" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#38" />
            </field>
            <field name="b">
              <ref refid="Mass#53" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#143" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#38" />
            </field>
            <field name="b">
              <ref refid="Mass#39" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#144" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#38" />
            </field>
            <field name="b">
              <ref refid="Mass#54" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#145" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#38" />
            </field>
            <field name="b">
              <ref refid="Mass#55" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#146" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#39" />
            </field>
            <field name="b">
              <ref refid="Mass#54" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#147" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#39" />
            </field>
            <field name="b">
              <ref refid="Mass#40" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#148" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#39" />
            </field>
            <field name="b">
              <ref refid="Mass#55" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#149" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#39" />
            </field>
            <field name="b">
              <ref refid="Mass#56" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#150" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#40" />
            </field>
            <field name="b">
              <ref refid="Mass#55" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#151" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#40" />
            </field>
            <field name="b">
              <ref refid="Mass#41" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#152" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#40" />
            </field>
            <field name="b">
              <ref refid="Mass#56" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#153" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#40" />
            </field>
            <field name="b">
              <ref refid="Mass#57" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#154" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#41" />
            </field>
            <field name="b">
              <ref refid="Mass#56" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#155" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#41" />
            </field>
            <field name="b">
              <ref refid="Mass#42" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#156" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#41" />
            </field>
            <field name="b">
              <ref refid="Mass#57" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#157" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#41" />
            </field>
            <field name="b">
              <ref refid="Mass#58" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#158" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#42" />
            </field>
            <field name="b">
              <ref refid="Mass#57" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#159" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#42" />
            </field>
            <field name="b">
              <ref refid="Mass#43" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#160" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#42" />
            </field>
            <field name="b">
              <ref refid="Mass#58" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#161" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#42" />
            </field>
            <field name="b">
              <ref refid="Mass#59" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#162" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#43" />
            </field>
            <field name="b">
              <ref refid="Mass#58" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#163" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#43" />
            </field>
            <field name="b">
              <ref refid="Mass#44" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#164" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#43" />
            </field>
            <field name="b">
              <ref refid="Mass#59" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#165" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#43" />
            </field>
            <field name="b">
              <ref refid="Mass#60" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#166" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#44" />
            </field>
            <field name="b">
              <ref refid="Mass#59" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#167" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#44" />
            </field>
            <field name="b">
              <ref refid="Mass#45" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#168" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#44" />
            </field>
            <field name="b">
              <ref refid="Mass#60" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#169" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#44" />
            </field>
            <field name="b">
              <ref refid="Mass#61" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#170" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#45" />
            </field>
            <field name="b">
              <ref refid="Mass#60" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#171" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#45" />
            </field>
            <field name="b">
              <ref refid="Mass#46" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#172" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#45" />
            </field>
            <field name="b">
              <ref refid="Mass#61" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#173" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#45" />
            </field>
            <field name="b">
              <ref refid="Mass#62" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#174" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#46" />
            </field>
            <field name="b">
              <ref refid="Mass#61" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#175" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#46" />
            </field>
            <field name="b">
              <ref refid="Mass#47" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#176" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#46" />
            </field>
            <field name="b">
              <ref refid="Mass#62" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#177" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#46" />
            </field>
            <field name="b">
              <ref refid="Mass#63" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#178" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#47" />
            </field>
            <field name="b">
              <ref refid="Mass#62" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#179" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#47" />
            </field>
            <field name="b">
              <ref refid="Mass#48" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#180" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#47" />
            </field>
            <field name="b">
              <ref refid="Mass#63" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#181" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#47" />
            </field>
            <field name="b">
              <ref refid="Mass#64" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#182" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#48" />
            </field>
            <field name="b">
              <ref refid="Mass#63" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#183" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#48" />
            </field>
            <field name="b">
              <ref refid="Mass#64" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#184" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#49" />
            </field>
            <field name="b">
              <ref refid="Mass#50" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#185" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#49" />
            </field>
            <field name="b">
              <ref refid="Mass#65" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#186" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#49" />
            </field>
            <field name="b">
              <ref refid="Mass#66" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#187" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#50" />
            </field>
            <field name="b">
              <ref refid="Mass#65" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#188" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#50" />
            </field>
            <field name="b">
              <ref refid="Mass#51" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#189" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#50" />
            </field>
            <field name="b">
              <ref refid="Mass#66" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#190" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#50" />
            </field>
            <field name="b">
              <ref refid="Mass#67" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#191" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#51" />
            </field>
            <field name="b">
              <ref refid="Mass#66" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#192" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#51" />
            </field>
            <field name="b">
              <ref refid="Mass#52" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#193" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#51" />
            </field>
            <field name="b">
              <ref refid="Mass#67" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#194" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#51" />
            </field>
            <field name="b">
              <ref refid="Mass#68" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#195" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#52" />
            </field>
            <field name="b">
              <ref refid="Mass#67" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#196" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#52" />
            </field>
            <field name="b">
              <ref refid="Mass#53" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#197" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#52" />
            </field>
            <field name="b">
              <ref refid="Mass#68" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#198" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#52" />
            </field>
            <field name="b">
              <ref refid="Mass#69" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#199" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#53" />
            </field>
            <field name="b">
              <ref refid="Mass#68" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#200" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#53" />
            </field>
            <field name="b">
              <ref refid="Mass#54" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#201" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#53" />
            </field>
            <field name="b">
              <ref refid="Mass#69" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#202" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#53" />
            </field>
            <field name="b">
              <ref refid="Mass#70" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#203" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#54" />
            </field>
            <field name="b">
              <ref refid="Mass#69" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#204" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#54" />
            </field>
            <field name="b">
              <ref refid="Mass#55" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#205" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#54" />
            </field>
            <field name="b">
              <ref refid="Mass#70" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#206" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#54" />
            </field>
            <field name="b">
              <ref refid="Mass#71" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#207" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#55" />
            </field>
            <field name="b">
              <ref refid="Mass#70" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#208" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#55" />
            </field>
            <field name="b">
              <ref refid="Mass#56" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#209" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#55" />
            </field>
            <field name="b">
              <ref refid="Mass#71" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#210" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#55" />
            </field>
            <field name="b">
              <ref refid="Mass#72" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#211" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#56" />
            </field>
            <field name="b">
              <ref refid="Mass#71" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#212" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#56" />
            </field>
            <field name="b">
              <ref refid="Mass#57" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#213" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#56" />
            </field>
            <field name="b">
              <ref refid="Mass#72" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#214" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#56" />
            </field>
            <field name="b">
              <ref refid="Mass#73" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#215" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#57" />
            </field>
            <field name="b">
              <ref refid="Mass#72" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#216" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#57" />
            </field>
            <field name="b">
              <ref refid="Mass#58" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#217" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#57" />
            </field>
            <field name="b">
              <ref refid="Mass#73" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#218" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#57" />
            </field>
            <field name="b">
              <ref refid="Mass#74" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#219" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#58" />
            </field>
            <field name="b">
              <ref refid="Mass#73" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#220" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#58" />
            </field>
            <field name="b">
              <ref refid="Mass#59" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#221" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#58" />
            </field>
            <field name="b">
              <ref refid="Mass#74" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#222" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#58" />
            </field>
            <field name="b">
              <ref refid="Mass#75" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#223" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#59" />
            </field>
            <field name="b">
              <ref refid="Mass#74" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#224" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#59" />
            </field>
            <field name="b">
              <ref refid="Mass#60" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#225" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#59" />
            </field>
            <field name="b">
              <ref refid="Mass#75" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#226" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#59" />
            </field>
            <field name="b">
              <ref refid="Mass#76" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#227" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#60" />
            </field>
            <field name="b">
              <ref refid="Mass#75" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#228" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#60" />
            </field>
            <field name="b">
              <ref refid="Mass#61" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#229" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#60" />
            </field>
            <field name="b">
              <ref refid="Mass#76" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#230" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#60" />
            </field>
            <field name="b">
              <ref refid="Mass#77" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#231" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#61" />
            </field>
            <field name="b">
              <ref refid="Mass#76" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#232" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#61" />
            </field>
            <field name="b">
              <ref refid="Mass#62" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#233" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#61" />
            </field>
            <field name="b">
              <ref refid="Mass#77" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#234" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#61" />
            </field>
            <field name="b">
              <ref refid="Mass#78" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#235" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#62" />
            </field>
            <field name="b">
              <ref refid="Mass#77" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#236" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#62" />
            </field>
            <field name="b">
              <ref refid="Mass#63" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#237" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#62" />
            </field>
            <field name="b">
              <ref refid="Mass#78" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#238" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#62" />
            </field>
            <field name="b">
              <ref refid="Mass#79" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#239" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#63" />
            </field>
            <field name="b">
              <ref refid="Mass#78" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#240" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#63" />
            </field>
            <field name="b">
              <ref refid="Mass#64" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#241" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#63" />
            </field>
            <field name="b">
              <ref refid="Mass#79" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#242" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#63" />
            </field>
            <field name="b">
              <ref refid="Mass#80" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#243" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#64" />
            </field>
            <field name="b">
              <ref refid="Mass#79" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#244" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#64" />
            </field>
            <field name="b">
              <ref refid="Mass#80" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#245" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#65" />
            </field>
            <field name="b">
              <ref refid="Mass#66" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#246" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#65" />
            </field>
            <field name="b">
              <ref refid="Mass#81" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#247" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#65" />
            </field>
            <field name="b">
              <ref refid="Mass#82" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#248" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#66" />
            </field>
            <field name="b">
              <ref refid="Mass#81" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#249" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#66" />
            </field>
            <field name="b">
              <ref refid="Mass#67" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#250" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#66" />
            </field>
            <field name="b">
              <ref refid="Mass#82" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#251" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#66" />
            </field>
            <field name="b">
              <ref refid="Mass#83" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#252" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#67" />
            </field>
            <field name="b">
              <ref refid="Mass#82" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#253" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#67" />
            </field>
            <field name="b">
              <ref refid="Mass#68" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#254" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#67" />
            </field>
            <field name="b">
              <ref refid="Mass#83" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#255" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#67" />
            </field>
            <field name="b">
              <ref refid="Mass#84" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#256" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#68" />
            </field>
            <field name="b">
              <ref refid="Mass#83" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#257" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#68" />
            </field>
            <field name="b">
              <ref refid="Mass#69" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#258" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#68" />
            </field>
            <field name="b">
              <ref refid="Mass#84" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#259" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#68" />
            </field>
            <field name="b">
              <ref refid="Mass#85" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#260" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#69" />
            </field>
            <field name="b">
              <ref refid="Mass#84" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#261" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#69" />
            </field>
            <field name="b">
              <ref refid="Mass#70" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#262" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#69" />
            </field>
            <field name="b">
              <ref refid="Mass#85" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#263" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#69" />
            </field>
            <field name="b">
              <ref refid="Mass#86" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#264" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#70" />
            </field>
            <field name="b">
              <ref refid="Mass#85" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#265" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#70" />
            </field>
            <field name="b">
              <ref refid="Mass#71" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#266" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#70" />
            </field>
            <field name="b">
              <ref refid="Mass#86" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#267" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#70" />
            </field>
            <field name="b">
              <ref refid="Mass#87" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#268" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#71" />
            </field>
            <field name="b">
              <ref refid="Mass#86" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#269" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#71" />
            </field>
            <field name="b">
              <ref refid="Mass#72" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#270" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#71" />
            </field>
            <field name="b">
              <ref refid="Mass#87" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#271" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#71" />
            </field>
            <field name="b">
              <ref refid="Mass#88" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#272" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#72" />
            </field>
            <field name="b">
              <ref refid="Mass#87" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#273" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#72" />
            </field>
            <field name="b">
              <ref refid="Mass#73" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#274" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#72" />
            </field>
            <field name="b">
              <ref refid="Mass#88" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#275" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#72" />
            </field>
            <field name="b">
              <ref refid="Mass#89" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#276" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#73" />
            </field>
            <field name="b">
              <ref refid="Mass#88" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#277" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#73" />
            </field>
            <field name="b">
              <ref refid="Mass#74" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#278" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#73" />
            </field>
            <field name="b">
              <ref refid="Mass#89" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#279" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#73" />
            </field>
            <field name="b">
              <ref refid="Mass#90" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#280" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#74" />
            </field>
            <field name="b">
              <ref refid="Mass#89" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#281" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#74" />
            </field>
            <field name="b">
              <ref refid="Mass#75" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#282" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#74" />
            </field>
            <field name="b">
              <ref refid="Mass#90" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#283" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#74" />
            </field>
            <field name="b">
              <ref refid="Mass#91" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#284" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#75" />
            </field>
            <field name="b">
              <ref refid="Mass#90" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#285" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#75" />
            </field>
            <field name="b">
              <ref refid="Mass#76" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#286" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#75" />
            </field>
            <field name="b">
              <ref refid="Mass#91" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#287" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#75" />
            </field>
            <field name="b">
              <ref refid="Mass#92" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#288" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#76" />
            </field>
            <field name="b">
              <ref refid="Mass#91" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#289" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#76" />
            </field>
            <field name="b">
              <ref refid="Mass#77" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#290" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#76" />
            </field>
            <field name="b">
              <ref refid="Mass#92" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#291" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#76" />
            </field>
            <field name="b">
              <ref refid="Mass#93" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#292" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#77" />
            </field>
            <field name="b">
              <ref refid="Mass#92" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#293" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#77" />
            </field>
            <field name="b">
              <ref refid="Mass#78" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#294" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#77" />
            </field>
            <field name="b">
              <ref refid="Mass#93" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#295" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#77" />
            </field>
            <field name="b">
              <ref refid="Mass#94" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#296" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#78" />
            </field>
            <field name="b">
              <ref refid="Mass#93" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#297" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#78" />
            </field>
            <field name="b">
              <ref refid="Mass#79" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#298" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#78" />
            </field>
            <field name="b">
              <ref refid="Mass#94" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#299" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#78" />
            </field>
            <field name="b">
              <ref refid="Mass#95" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#300" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#79" />
            </field>
            <field name="b">
              <ref refid="Mass#94" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#301" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#79" />
            </field>
            <field name="b">
              <ref refid="Mass#80" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#302" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#79" />
            </field>
            <field name="b">
              <ref refid="Mass#95" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#303" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#79" />
            </field>
            <field name="b">
              <ref refid="Mass#96" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#304" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#80" />
            </field>
            <field name="b">
              <ref refid="Mass#95" />
            </field>
            <field name="restLength">
              <double>30.805843601498726</double>
            </field>
          </object>
          <object id="Spring#305" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#80" />
            </field>
            <field name="b">
              <ref refid="Mass#96" />
            </field>
            <field name="restLength">
              <double>18.0</double>
            </field>
          </object>
          <object id="Spring#306" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#81" />
            </field>
            <field name="b">
              <ref refid="Mass#82" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#307" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#82" />
            </field>
            <field name="b">
              <ref refid="Mass#83" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#308" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#83" />
            </field>
            <field name="b">
              <ref refid="Mass#84" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#309" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#84" />
            </field>
            <field name="b">
              <ref refid="Mass#85" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#310" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#85" />
            </field>
            <field name="b">
              <ref refid="Mass#86" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#311" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#86" />
            </field>
            <field name="b">
              <ref refid="Mass#87" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#312" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#87" />
            </field>
            <field name="b">
              <ref refid="Mass#88" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#313" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#88" />
            </field>
            <field name="b">
              <ref refid="Mass#89" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#314" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#89" />
            </field>
            <field name="b">
              <ref refid="Mass#90" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#315" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#90" />
            </field>
            <field name="b">
              <ref refid="Mass#91" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#316" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#91" />
            </field>
            <field name="b">
              <ref refid="Mass#92" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#317" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#92" />
            </field>
            <field name="b">
              <ref refid="Mass#93" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#318" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#93" />
            </field>
            <field name="b">
              <ref refid="Mass#94" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#319" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#94" />
            </field>
            <field name="b">
              <ref refid="Mass#95" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#320" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#95" />
            </field>
            <field name="b">
              <ref refid="Mass#96" />
            </field>
            <field name="restLength">
              <double>25.0</double>
            </field>
          </object>
          <object id="Spring#321" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#97" />
            </field>
            <field name="b">
              <ref refid="Mass#1" />
            </field>
            <field name="restLength">
              <double>61.18823416311342</double>
            </field>
          </object>
          <object id="Spring#322" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#97" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>67.08203932499369</double>
            </field>
          </object>
          <object id="Spring#323" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#98" />
            </field>
            <field name="b">
              <ref refid="Mass#1" />
            </field>
            <field name="restLength">
              <double>45.044422518220834</double>
            </field>
          </object>
          <object id="Spring#324" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#98" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>49.24428900898052</double>
            </field>
          </object>
          <object id="Spring#325" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#98" />
            </field>
            <field name="b">
              <ref refid="Mass#33" />
            </field>
            <field name="restLength">
              <double>58.89821729050889</double>
            </field>
          </object>
          <object id="Spring#326" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#97" />
            </field>
            <field name="b">
              <ref refid="Mass#98" />
            </field>
            <field name="restLength">
              <double>18.027756377319946</double>
            </field>
          </object>
          <object id="Spring#327" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#99" />
            </field>
            <field name="b">
              <ref refid="Mass#33" />
            </field>
            <field name="restLength">
              <double>30.265491900843113</double>
            </field>
          </object>
          <object id="Spring#328" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#99" />
            </field>
            <field name="b">
              <ref refid="Mass#49" />
            </field>
            <field name="restLength">
              <double>37.20215047547655</double>
            </field>
          </object>
          <object id="Spring#329" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#99" />
            </field>
            <field name="b">
              <ref refid="Mass#65" />
            </field>
            <field name="restLength">
              <double>50.0</double>
            </field>
          </object>
          <object id="Spring#330" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#98" />
            </field>
            <field name="b">
              <ref refid="Mass#99" />
            </field>
            <field name="restLength">
              <double>37.16180835212409</double>
            </field>
          </object>
          <object id="Spring#331" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#100" />
            </field>
            <field name="b">
              <ref refid="Mass#65" />
            </field>
            <field name="restLength">
              <double>23.430749027719962</double>
            </field>
          </object>
          <object id="Spring#332" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#100" />
            </field>
            <field name="b">
              <ref refid="Mass#81" />
            </field>
            <field name="restLength">
              <double>15.0</double>
            </field>
          </object>
          <object id="Spring#333" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#99" />
            </field>
            <field name="b">
              <ref refid="Mass#100" />
            </field>
            <field name="restLength">
              <double>59.90826320300064</double>
            </field>
          </object>
          <object id="Muscle#1" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#101" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#2" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#101" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#3" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#102" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#4" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#102" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#5" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#103" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#6" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#103" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#7" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#104" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#8" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#104" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#9" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#105" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#10" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#105" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#11" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#106" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#12" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#106" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#13" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#107" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#14" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#107" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#15" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#108" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
          <object id="Muscle#16" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="amplitude">
              <double>0.4</double>
            </field>
            <field name="b">
              <ref refid="Mass#108" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>23.58495283014151</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springyness">
        <double>0.4</double>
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
            <double>0.9</double>
          </field>
          <field name="direction">
            <string>forward</string>
          </field>
          <field name="phase">
            <double>0.0</double>
          </field>
          <field name="speed">
            <double>0.015</double>
          </field>
        </object>
      </field>
      <field name="width">
        <int>535</int>
      </field>
    </object>
  </field>
</object>
