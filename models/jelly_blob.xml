<?xml version="1.0" encoding="UTF-8"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="autoReverse">
        <boolean>true</boolean>
      </field>
      <field name="comment">
        <string>A soft wobbling dome. Very low springyness: it squashes and creeps.</string>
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
        <int>122</int>
      </field>
      <field name="metadata">
        <object id="Metadata#1" type="com.sodaplay.soda.constructor2.model.Metadata">
          <field name="pairs">
            <list class="java.util.Vector" />
          </field>
        </object>
      </field>
      <field name="name">
        <string>Jelly Blob</string>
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
              <double>74.0</double>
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
              <double>98.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>122.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>146.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>170.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>194.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>52.0</double>
            </field>
            <field name="y">
              <double>10.005</double>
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
              <double>75.333</double>
            </field>
            <field name="y">
              <double>17.223</double>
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
              <double>98.667</double>
            </field>
            <field name="y">
              <double>22.217</double>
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
              <double>122.0</double>
            </field>
            <field name="y">
              <double>24.0</double>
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
              <double>145.333</double>
            </field>
            <field name="y">
              <double>22.217</double>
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
              <double>168.667</double>
            </field>
            <field name="y">
              <double>17.223</double>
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
              <double>192.0</double>
            </field>
            <field name="y">
              <double>10.005</double>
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
              <double>54.0</double>
            </field>
            <field name="y">
              <double>20.011</double>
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
              <double>76.667</double>
            </field>
            <field name="y">
              <double>34.446</double>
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
              <double>99.333</double>
            </field>
            <field name="y">
              <double>44.435</double>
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
              <double>122.0</double>
            </field>
            <field name="y">
              <double>48.0</double>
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
              <double>144.667</double>
            </field>
            <field name="y">
              <double>44.435</double>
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
              <double>167.333</double>
            </field>
            <field name="y">
              <double>34.446</double>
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
              <double>190.0</double>
            </field>
            <field name="y">
              <double>20.011</double>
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
              <double>56.0</double>
            </field>
            <field name="y">
              <double>30.016</double>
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
              <double>78.0</double>
            </field>
            <field name="y">
              <double>51.668</double>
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
              <double>100.0</double>
            </field>
            <field name="y">
              <double>66.652</double>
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
              <double>122.0</double>
            </field>
            <field name="y">
              <double>72.0</double>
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
              <double>144.0</double>
            </field>
            <field name="y">
              <double>66.652</double>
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
              <double>166.0</double>
            </field>
            <field name="y">
              <double>51.668</double>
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
              <double>188.0</double>
            </field>
            <field name="y">
              <double>30.016</double>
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
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>10.202941977684672</double>
            </field>
          </object>
          <object id="Spring#2" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>30.633194707702295</double>
            </field>
          </object>
          <object id="Spring#3" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#8" />
            </field>
            <field name="restLength">
              <double>24.168161390556794</double>
            </field>
          </object>
          <object id="Spring#4" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>33.197228468653826</double>
            </field>
          </object>
          <object id="Spring#5" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>28.46795774199477</double>
            </field>
          </object>
          <object id="Spring#6" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>33.94112549695428</double>
            </field>
          </object>
          <object id="Spring#7" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>32.2183795061142</double>
            </field>
          </object>
          <object id="Spring#8" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>32.2183795061142</double>
            </field>
          </object>
          <object id="Spring#9" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>33.94112549695428</double>
            </field>
          </object>
          <object id="Spring#10" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>28.46795774199477</double>
            </field>
          </object>
          <object id="Spring#11" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>33.197228468653826</double>
            </field>
          </object>
          <object id="Spring#12" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>24.168161390556794</double>
            </field>
          </object>
          <object id="Spring#13" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>30.633194707702295</double>
            </field>
          </object>
          <object id="Spring#14" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>10.202941977684672</double>
            </field>
          </object>
          <object id="Spring#15" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>24.42393115368613</double>
            </field>
          </object>
          <object id="Spring#16" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>10.203922579086925</double>
            </field>
          </object>
          <object id="Spring#17" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>34.72496753058237</double>
            </field>
          </object>
          <object id="Spring#18" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>21.51440989197705</double>
            </field>
          </object>
          <object id="Spring#19" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>23.86243055516349</double>
            </field>
          </object>
          <object id="Spring#20" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>36.28350787892483</double>
            </field>
          </object>
          <object id="Spring#21" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>25.170388177380183</double>
            </field>
          </object>
          <object id="Spring#22" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>23.40102514848441</double>
            </field>
          </object>
          <object id="Spring#23" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>34.77343782256796</double>
            </field>
          </object>
          <object id="Spring#24" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>30.518553602685696</double>
            </field>
          </object>
          <object id="Spring#25" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>23.40102514848441</double>
            </field>
          </object>
          <object id="Spring#26" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>30.518553602685696</double>
            </field>
          </object>
          <object id="Spring#27" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>34.77343782256796</double>
            </field>
          </object>
          <object id="Spring#28" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>23.86243055516349</double>
            </field>
          </object>
          <object id="Spring#29" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>25.170388177380183</double>
            </field>
          </object>
          <object id="Spring#30" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>36.28350787892483</double>
            </field>
          </object>
          <object id="Spring#31" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>24.42393115368613</double>
            </field>
          </object>
          <object id="Spring#32" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>21.51440989197705</double>
            </field>
          </object>
          <object id="Spring#33" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>34.72496753058237</double>
            </field>
          </object>
          <object id="Spring#34" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>10.203922579086925</double>
            </field>
          </object>
          <object id="Spring#35" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>26.87307414495037</double>
            </field>
          </object>
          <object id="Spring#36" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>10.20294197768467</double>
            </field>
          </object>
          <object id="Spring#37" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>39.726133073834404</double>
            </field>
          </object>
          <object id="Spring#38" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="restLength">
              <double>21.136456396472898</double>
            </field>
          </object>
          <object id="Spring#39" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>24.769490850641237</double>
            </field>
          </object>
          <object id="Spring#40" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>39.77003048779319</double>
            </field>
          </object>
          <object id="Spring#41" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>22.52583356948195</double>
            </field>
          </object>
          <object id="Spring#42" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="restLength">
              <double>22.945633876622367</double>
            </field>
          </object>
          <object id="Spring#43" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>35.68784266385403</double>
            </field>
          </object>
          <object id="Spring#44" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>28.842626510080528</double>
            </field>
          </object>
          <object id="Spring#45" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="restLength">
              <double>22.945633876622367</double>
            </field>
          </object>
          <object id="Spring#46" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>28.842626510080528</double>
            </field>
          </object>
          <object id="Spring#47" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>35.68784266385403</double>
            </field>
          </object>
          <object id="Spring#48" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="restLength">
              <double>24.769490850641237</double>
            </field>
          </object>
          <object id="Spring#49" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>22.52583356948195</double>
            </field>
          </object>
          <object id="Spring#50" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>39.77003048779319</double>
            </field>
          </object>
          <object id="Spring#51" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="restLength">
              <double>26.87307414495037</double>
            </field>
          </object>
          <object id="Spring#52" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>21.136456396472898</double>
            </field>
          </object>
          <object id="Spring#53" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>39.726133073834404</double>
            </field>
          </object>
          <object id="Spring#54" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#21" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>10.20294197768467</double>
            </field>
          </object>
          <object id="Spring#55" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#22" />
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="restLength">
              <double>30.867606062019128</double>
            </field>
          </object>
          <object id="Spring#56" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#23" />
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="restLength">
              <double>26.61804380490798</double>
            </field>
          </object>
          <object id="Spring#57" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#24" />
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="restLength">
              <double>22.640695749026793</double>
            </field>
          </object>
          <object id="Spring#58" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#25" />
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="restLength">
              <double>22.640695749026793</double>
            </field>
          </object>
          <object id="Spring#59" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#26" />
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="restLength">
              <double>26.61804380490798</double>
            </field>
          </object>
          <object id="Spring#60" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#27" />
            </field>
            <field name="b">
              <ref refid="Mass#28" />
            </field>
            <field name="restLength">
              <double>30.867606062019128</double>
            </field>
          </object>
          <object id="Muscle#1" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="amplitude">
              <double>0.8</double>
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#2" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="amplitude">
              <double>0.8</double>
            </field>
            <field name="b">
              <ref refid="Mass#3" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#3" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>17.274507749860774</double>
            </field>
          </object>
          <object id="Muscle#4" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="amplitude">
              <double>0.8</double>
            </field>
            <field name="b">
              <ref refid="Mass#4" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#5" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>22.227010100326133</double>
            </field>
          </object>
          <object id="Muscle#6" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="amplitude">
              <double>0.8</double>
            </field>
            <field name="b">
              <ref refid="Mass#5" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#7" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#8" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="amplitude">
              <double>0.8</double>
            </field>
            <field name="b">
              <ref refid="Mass#6" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#9" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>22.227010100326133</double>
            </field>
          </object>
          <object id="Muscle#10" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="amplitude">
              <double>0.8</double>
            </field>
            <field name="b">
              <ref refid="Mass#7" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#11" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>17.274507749860774</double>
            </field>
          </object>
          <object id="Muscle#12" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>17.274584944362626</double>
            </field>
          </object>
          <object id="Muscle#13" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>22.227979665277726</double>
            </field>
          </object>
          <object id="Muscle#14" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#18" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#15" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#19" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>22.227979665277726</double>
            </field>
          </object>
          <object id="Muscle#16" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>17.274584944362626</double>
            </field>
          </object>
          <object id="Muscle#17" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#16" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>17.273510731753404</double>
            </field>
          </object>
          <object id="Muscle#18" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#24" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>22.227010100326133</double>
            </field>
          </object>
          <object id="Muscle#19" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#25" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>24.0</double>
            </field>
          </object>
          <object id="Muscle#20" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#26" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>22.227010100326133</double>
            </field>
          </object>
          <object id="Muscle#21" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#20" />
            </field>
            <field name="amplitude">
              <double>0.24</double>
            </field>
            <field name="b">
              <ref refid="Mass#27" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>17.273510731753404</double>
            </field>
          </object>
        </list>
      </field>
      <field name="springyness">
        <double>0.12</double>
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
            <double>0.7</double>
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
        <int>244</int>
      </field>
    </object>
  </field>
</object>
