<?xml version="1.0" encoding="UTF-8"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="autoReverse">
        <boolean>true</boolean>
      </field>
      <field name="comment">
        <string>A little box on three long, splayed, wobbly legs. Soft springs.</string>
      </field>
      <field name="friction">
        <double>0.05</double>
      </field>
      <field name="gravity">
        <double>0.05</double>
      </field>
      <field name="gravityDirection">
        <int>1</int>
      </field>
      <field name="height">
        <int>240</int>
      </field>
      <field name="metadata">
        <object id="Metadata#1" type="com.sodaplay.soda.constructor2.model.Metadata">
          <field name="pairs">
            <list class="java.util.Vector" />
          </field>
        </object>
      </field>
      <field name="name">
        <string>Stilt Strider</string>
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
              <double>100.0</double>
            </field>
            <field name="y">
              <double>130.0</double>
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
              <double>150.0</double>
            </field>
            <field name="y">
              <double>130.0</double>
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
              <double>200.0</double>
            </field>
            <field name="y">
              <double>130.0</double>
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
              <double>250.0</double>
            </field>
            <field name="y">
              <double>130.0</double>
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
              <double>100.0</double>
            </field>
            <field name="y">
              <double>175.0</double>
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
              <double>175.0</double>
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
              <double>200.0</double>
            </field>
            <field name="y">
              <double>175.0</double>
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
              <double>250.0</double>
            </field>
            <field name="y">
              <double>175.0</double>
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
              <double>315.0</double>
            </field>
            <field name="y">
              <double>190.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>175.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>300.0</double>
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
              <double>50.0</double>
            </field>
          </object>
          <object id="Spring#2" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="restLength">
              <double>45.0</double>
            </field>
          </object>
          <object id="Spring#3" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="restLength">
              <double>67.26812023536856</double>
            </field>
          </object>
          <object id="Spring#4" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="restLength">
              <double>67.26812023536856</double>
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
              <double>50.0</double>
            </field>
          </object>
          <object id="Spring#6" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="restLength">
              <double>45.0</double>
            </field>
          </object>
          <object id="Spring#7" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="restLength">
              <double>67.26812023536856</double>
            </field>
          </object>
          <object id="Spring#8" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="restLength">
              <double>67.26812023536856</double>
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
              <double>50.0</double>
            </field>
          </object>
          <object id="Spring#10" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="restLength">
              <double>45.0</double>
            </field>
          </object>
          <object id="Spring#11" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>67.26812023536856</double>
            </field>
          </object>
          <object id="Spring#12" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="restLength">
              <double>67.26812023536856</double>
            </field>
          </object>
          <object id="Spring#13" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>45.0</double>
            </field>
          </object>
          <object id="Spring#14" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="restLength">
              <double>50.0</double>
            </field>
          </object>
          <object id="Spring#15" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="restLength">
              <double>50.0</double>
            </field>
          </object>
          <object id="Spring#16" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>50.0</double>
            </field>
          </object>
          <object id="Spring#17" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>66.70832032063167</double>
            </field>
          </object>
          <object id="Spring#18" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>88.45903006477066</double>
            </field>
          </object>
          <object id="Muscle#1" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="amplitude">
              <double>0.15</double>
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>139.2838827718412</double>
            </field>
          </object>
          <object id="Muscle#2" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="amplitude">
              <double>0.15</double>
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>164.01219466856725</double>
            </field>
          </object>
          <object id="Muscle#3" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="amplitude">
              <double>0.15</double>
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>132.38202294873727</double>
            </field>
          </object>
          <object id="Muscle#4" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="amplitude">
              <double>0.15</double>
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>132.38202294873727</double>
            </field>
          </object>
          <object id="Muscle#5" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="amplitude">
              <double>0.15</double>
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>164.01219466856725</double>
            </field>
          </object>
          <object id="Muscle#6" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="amplitude">
              <double>0.15</double>
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>139.2838827718412</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springyness">
        <double>0.15</double>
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
            <double>0.02</double>
          </field>
        </object>
      </field>
      <field name="width">
        <int>365</int>
      </field>
    </object>
  </field>
</object>
