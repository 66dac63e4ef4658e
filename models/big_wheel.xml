<?xml version="1.0" encoding="UTF-8"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="autoReverse">
        <boolean>true</boolean>
      </field>
      <field name="comment">
        <string>A rim on a stiff hub; a bulge runs round and it rolls.</string>
      </field>
      <field name="friction">
        <double>0.02</double>
      </field>
      <field name="gravity">
        <double>0.2</double>
      </field>
      <field name="gravityDirection">
        <int>1</int>
      </field>
      <field name="height">
        <int>190</int>
      </field>
      <field name="metadata">
        <object id="Metadata#1" type="com.sodaplay.soda.constructor2.model.Metadata">
          <field name="pairs">
            <list class="java.util.Vector" />
          </field>
        </object>
      </field>
      <field name="name">
        <string>Big Wheel</string>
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
              <double>120.0</double>
            </field>
            <field name="y">
              <double>70.0</double>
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
              <double>120.0</double>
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
              <double>146.788</double>
            </field>
            <field name="y">
              <double>5.328</double>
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
              <double>169.497</double>
            </field>
            <field name="y">
              <double>20.503</double>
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
              <double>184.672</double>
            </field>
            <field name="y">
              <double>43.212</double>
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
              <double>190.0</double>
            </field>
            <field name="y">
              <double>70.0</double>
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
              <double>184.672</double>
            </field>
            <field name="y">
              <double>96.788</double>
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
              <double>169.497</double>
            </field>
            <field name="y">
              <double>119.497</double>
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
              <double>146.788</double>
            </field>
            <field name="y">
              <double>134.672</double>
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
              <double>120.0</double>
            </field>
            <field name="y">
              <double>140.0</double>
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
              <double>93.212</double>
            </field>
            <field name="y">
              <double>134.672</double>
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
              <double>70.503</double>
            </field>
            <field name="y">
              <double>119.497</double>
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
              <double>55.328</double>
            </field>
            <field name="y">
              <double>96.788</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>70.0</double>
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
              <double>55.328</double>
            </field>
            <field name="y">
              <double>43.212</double>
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
              <double>70.503</double>
            </field>
            <field name="y">
              <double>20.503</double>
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
              <double>93.212</double>
            </field>
            <field name="y">
              <double>5.328</double>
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
              <double>120.0</double>
            </field>
            <field name="y">
              <double>42.0</double>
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
              <double>139.799</double>
            </field>
            <field name="y">
              <double>50.201</double>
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
              <double>148.0</double>
            </field>
            <field name="y">
              <double>70.0</double>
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
              <double>139.799</double>
            </field>
            <field name="y">
              <double>89.799</double>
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
              <double>120.0</double>
            </field>
            <field name="y">
              <double>98.0</double>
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
              <double>100.201</double>
            </field>
            <field name="y">
              <double>89.799</double>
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
              <double>92.0</double>
            </field>
            <field name="y">
              <double>70.0</double>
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
              <double>100.201</double>
            </field>
            <field name="y">
              <double>50.201</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springs">
        <list class="java.util.Vector">
          <object id="Spring#1" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#3" />
            </field>
            <field name="restLength">
              <double>27.31271733094312</double>
            </field>
          </object>
          <object id="Spring#2" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#4" />
            </field>
            <field name="restLength">
              <double>53.57542363808243</double>
            </field>
          </object>
          <object id="Spring#3" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#4" />
            </field>
            <field name="restLength">
              <double>27.312621734282487</double>
            </field>
          </object>
          <object id="Spring#4" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="restLength">
              <double>53.576066596942326</double>
            </field>
          </object>
          <object id="Spring#5" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="restLength">
              <double>27.31262173428248</double>
            </field>
          </object>
          <object id="Spring#6" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="restLength">
              <double>53.57542363808241</double>
            </field>
          </object>
          <object id="Spring#7" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="restLength">
              <double>27.312717330943105</double>
            </field>
          </object>
          <object id="Spring#8" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="restLength">
              <double>53.57599999999999</double>
            </field>
          </object>
          <object id="Spring#9" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="restLength">
              <double>27.312717330943105</double>
            </field>
          </object>
          <object id="Spring#10" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>53.57542363808241</double>
            </field>
          </object>
          <object id="Spring#11" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>27.31262173428248</double>
            </field>
          </object>
          <object id="Spring#12" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>53.576066596942326</double>
            </field>
          </object>
          <object id="Spring#13" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>27.312621734282487</double>
            </field>
          </object>
          <object id="Spring#14" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>53.57542363808243</double>
            </field>
          </object>
          <object id="Spring#15" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>27.31271733094312</double>
            </field>
          </object>
          <object id="Spring#16" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>53.57600000000001</double>
            </field>
          </object>
          <object id="Spring#17" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>27.312717330943105</double>
            </field>
          </object>
          <object id="Spring#18" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>53.57542363808241</double>
            </field>
          </object>
          <object id="Spring#19" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>27.312621734282487</double>
            </field>
          </object>
          <object id="Spring#20" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>53.57606659694233</double>
            </field>
          </object>
          <object id="Spring#21" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>27.312621734282487</double>
            </field>
          </object>
          <object id="Spring#22" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>53.57542363808241</double>
            </field>
          </object>
          <object id="Spring#23" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>27.312717330943105</double>
            </field>
          </object>
          <object id="Spring#24" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>53.57599999999999</double>
            </field>
          </object>
          <object id="Spring#25" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>27.312717330943105</double>
            </field>
          </object>
          <object id="Spring#26" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>53.57542363808241</double>
            </field>
          </object>
          <object id="Spring#27" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>27.312621734282487</double>
            </field>
          </object>
          <object id="Spring#28" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>53.57606659694233</double>
            </field>
          </object>
          <object id="Spring#29" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>27.312621734282487</double>
            </field>
          </object>
          <object id="Spring#30" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="restLength">
              <double>53.57542363808241</double>
            </field>
          </object>
          <object id="Spring#31" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="restLength">
              <double>27.312717330943105</double>
            </field>
          </object>
          <object id="Spring#32" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#3" />
            </field>
            <field name="restLength">
              <double>53.57600000000001</double>
            </field>
          </object>
          <object id="Spring#33" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#34" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>21.430277693021157</double>
            </field>
          </object>
          <object id="Spring#35" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>39.59797974644666</double>
            </field>
          </object>
          <object id="Spring#36" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>28.000014321424914</double>
            </field>
          </object>
          <object id="Spring#37" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>21.43027769302115</double>
            </field>
          </object>
          <object id="Spring#38" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>39.598000000000006</double>
            </field>
          </object>
          <object id="Spring#39" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#40" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>21.430277693021157</double>
            </field>
          </object>
          <object id="Spring#41" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>39.59797974644666</double>
            </field>
          </object>
          <object id="Spring#42" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>28.000014321424917</double>
            </field>
          </object>
          <object id="Spring#43" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>21.430277693021157</double>
            </field>
          </object>
          <object id="Spring#44" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>39.59800000000001</double>
            </field>
          </object>
          <object id="Spring#45" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#46" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>21.430277693021157</double>
            </field>
          </object>
          <object id="Spring#47" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>39.59797974644666</double>
            </field>
          </object>
          <object id="Spring#48" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>28.000014321424917</double>
            </field>
          </object>
          <object id="Spring#49" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>21.430277693021157</double>
            </field>
          </object>
          <object id="Spring#50" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>39.598000000000006</double>
            </field>
          </object>
          <object id="Spring#51" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#52" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>21.43027769302115</double>
            </field>
          </object>
          <object id="Spring#53" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>39.59797974644666</double>
            </field>
          </object>
          <object id="Spring#54" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>28.000014321424914</double>
            </field>
          </object>
          <object id="Spring#55" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>21.430277693021157</double>
            </field>
          </object>
          <object id="Spring#56" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>39.59800000000001</double>
            </field>
          </object>
          <object id="Muscle#1" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>42.0</double>
            </field>
          </object>
          <object id="Muscle#2" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="phase">
              <double>0.1</double>
            </field>
            <field name="restLength">
              <double>53.96425485448678</double>
            </field>
          </object>
          <object id="Muscle#3" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#3" />
            </field>
            <field name="phase">
              <double>0.9375</double>
            </field>
            <field name="restLength">
              <double>45.41401246311539</double>
            </field>
          </object>
          <object id="Muscle#4" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#3" />
            </field>
            <field name="phase">
              <double>0.037500000000000006</double>
            </field>
            <field name="restLength">
              <double>45.41400940238596</double>
            </field>
          </object>
          <object id="Muscle#5" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#4" />
            </field>
            <field name="phase">
              <double>0.875</double>
            </field>
            <field name="restLength">
              <double>41.999314375356185</double>
            </field>
          </object>
          <object id="Muscle#6" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#4" />
            </field>
            <field name="phase">
              <double>0.975</double>
            </field>
            <field name="restLength">
              <double>53.96363607096913</double>
            </field>
          </object>
          <object id="Muscle#7" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="phase">
              <double>0.8125</double>
            </field>
            <field name="restLength">
              <double>45.41400940238594</double>
            </field>
          </object>
          <object id="Muscle#8" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="phase">
              <double>0.9125</double>
            </field>
            <field name="restLength">
              <double>45.414012463115384</double>
            </field>
          </object>
          <object id="Muscle#9" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>42.0</double>
            </field>
          </object>
          <object id="Muscle#10" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="phase">
              <double>0.85</double>
            </field>
            <field name="restLength">
              <double>53.964254854486775</double>
            </field>
          </object>
          <object id="Muscle#11" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="phase">
              <double>0.6875</double>
            </field>
            <field name="restLength">
              <double>45.414012463115384</double>
            </field>
          </object>
          <object id="Muscle#12" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="phase">
              <double>0.7875</double>
            </field>
            <field name="restLength">
              <double>45.41400940238594</double>
            </field>
          </object>
          <object id="Muscle#13" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="phase">
              <double>0.625</double>
            </field>
            <field name="restLength">
              <double>41.99931437535618</double>
            </field>
          </object>
          <object id="Muscle#14" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="phase">
              <double>0.725</double>
            </field>
            <field name="restLength">
              <double>53.96363607096914</double>
            </field>
          </object>
          <object id="Muscle#15" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="phase">
              <double>0.5625</double>
            </field>
            <field name="restLength">
              <double>45.41400940238595</double>
            </field>
          </object>
          <object id="Muscle#16" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="phase">
              <double>0.6625</double>
            </field>
            <field name="restLength">
              <double>45.41401246311539</double>
            </field>
          </object>
          <object id="Muscle#17" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>42.0</double>
            </field>
          </object>
          <object id="Muscle#18" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="phase">
              <double>0.6</double>
            </field>
            <field name="restLength">
              <double>53.964254854486775</double>
            </field>
          </object>
          <object id="Muscle#19" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="phase">
              <double>0.4375</double>
            </field>
            <field name="restLength">
              <double>45.414012463115384</double>
            </field>
          </object>
          <object id="Muscle#20" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="phase">
              <double>0.5375</double>
            </field>
            <field name="restLength">
              <double>45.41400940238594</double>
            </field>
          </object>
          <object id="Muscle#21" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="phase">
              <double>0.375</double>
            </field>
            <field name="restLength">
              <double>41.999314375356164</double>
            </field>
          </object>
          <object id="Muscle#22" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="phase">
              <double>0.475</double>
            </field>
            <field name="restLength">
              <double>53.96363607096912</double>
            </field>
          </object>
          <object id="Muscle#23" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="phase">
              <double>0.3125</double>
            </field>
            <field name="restLength">
              <double>45.41400940238594</double>
            </field>
          </object>
          <object id="Muscle#24" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="phase">
              <double>0.4125</double>
            </field>
            <field name="restLength">
              <double>45.414012463115384</double>
            </field>
          </object>
          <object id="Muscle#25" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>42.0</double>
            </field>
          </object>
          <object id="Muscle#26" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="phase">
              <double>0.35</double>
            </field>
            <field name="restLength">
              <double>53.964254854486775</double>
            </field>
          </object>
          <object id="Muscle#27" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="phase">
              <double>0.1875</double>
            </field>
            <field name="restLength">
              <double>45.414012463115384</double>
            </field>
          </object>
          <object id="Muscle#28" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="phase">
              <double>0.2875</double>
            </field>
            <field name="restLength">
              <double>45.41400940238594</double>
            </field>
          </object>
          <object id="Muscle#29" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="phase">
              <double>0.125</double>
            </field>
            <field name="restLength">
              <double>41.99931437535617</double>
            </field>
          </object>
          <object id="Muscle#30" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="phase">
              <double>0.22499999999999998</double>
            </field>
            <field name="restLength">
              <double>53.96363607096912</double>
            </field>
          </object>
          <object id="Muscle#31" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="phase">
              <double>0.0625</double>
            </field>
            <field name="restLength">
              <double>45.41400940238595</double>
            </field>
          </object>
          <object id="Muscle#32" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="phase">
              <double>0.16249999999999998</double>
            </field>
            <field name="restLength">
              <double>45.414012463115384</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springyness">
        <double>0.35</double>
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
            <double>0.0015</double>
          </field>
        </object>
      </field>
      <field name="width">
        <int>240</int>
      </field>
    </object>
  </field>
</object>
