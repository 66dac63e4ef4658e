<?xml version="1.0" encoding="UTF-8"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="autoReverse">
        <boolean>true</boolean>
      </field>
      <field name="comment">
        <string>Three masses and two muscles: the smallest walker here.</string>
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
        <int>90</int>
      </field>
      <field name="metadata">
        <object id="Metadata#1" type="com.sodaplay.soda.constructor2.model.Metadata">
          <field name="pairs">
            <list class="java.util.Vector" />
          </field>
        </object>
      </field>
      <field name="name">
        <string>Pocket Tripod</string>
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
              <double>0.0</double>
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
              <double>130.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>40.0</double>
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
              <double>80.0</double>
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
              <ref refid="Mass#3" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>56.568542494923804</double>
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
              <ref refid="Mass#3" />
            </field>
            <field name="phase">
              <double>0.35</double>
            </field>
            <field name="restLength">
              <double>56.568542494923804</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springyness">
        <double>0.3</double>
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
            <double>0.03</double>
          </field>
        </object>
      </field>
      <field name="width">
        <int>180</int>
      </field>
    </object>
  </field>
</object>
