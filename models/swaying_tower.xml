<?xml version="1.0" encoding="UTF-8"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="autoReverse">
        <boolean>true</boolean>
      </field>
      <field name="comment">
        <string>A tall floppy tower that sways like a reed and stays put.</string>
      </field>
      <field name="friction">
        <double>0.04</double>
      </field>
      <field name="gravity">
        <double>0.05</double>
      </field>
      <field name="gravityDirection">
        <int>1</int>
      </field>
      <field name="height">
        <int>218</int>
      </field>
      <field name="metadata">
        <object id="Metadata#1" type="com.sodaplay.soda.constructor2.model.Metadata">
          <field name="pairs">
            <list class="java.util.Vector" />
          </field>
        </object>
      </field>
      <field name="name">
        <string>Swaying Tower</string>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>24.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>48.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>72.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>96.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>120.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>144.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>168.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>24.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>48.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>72.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>96.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>120.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>144.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>168.0</double>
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
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>40.0</double>
            </field>
          </object>
          <object id="Spring#2" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>40.0</double>
            </field>
          </object>
          <object id="Spring#3" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>40.0</double>
            </field>
          </object>
          <object id="Spring#4" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>40.0</double>
            </field>
          </object>
          <object id="Spring#5" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>40.0</double>
            </field>
          </object>
          <object id="Spring#6" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>40.0</double>
            </field>
          </object>
          <object id="Spring#7" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>40.0</double>
            </field>
          </object>
          <object id="Spring#8" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>40.0</double>
            </field>
          </object>
          <object id="Spring#9" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#10" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#11" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#3" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#12" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#13" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#4" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#14" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#15" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#16" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>24.0</double>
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
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#18" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#19" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#20" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#21" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Spring#22" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#1" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#2" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#3" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="phase">
              <double>0.9</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#4" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#3" />
            </field>
            <field name="phase">
              <double>0.4</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#5" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="phase">
              <double>0.8</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#6" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#4" />
            </field>
            <field name="phase">
              <double>0.3</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#7" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="phase">
              <double>0.7</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#8" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="phase">
              <double>0.19999999999999996</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#9" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="phase">
              <double>0.6</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#10" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="phase">
              <double>0.09999999999999998</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#11" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#12" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#13" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="phase">
              <double>0.3999999999999999</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
          <object id="Muscle#14" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="amplitude">
              <double>0.3</double>
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="phase">
              <double>0.8999999999999999</double>
            </field>
            <field name="restLength">
              <double>46.647615158762406</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springyness">
        <double>0.2</double>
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
        <int>140</int>
      </field>
    </object>
  </field>
</object>
