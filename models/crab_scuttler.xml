<?xml version="1.0" encoding="UTF-8"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="autoReverse">
        <boolean>true</boolean>
      </field>
      <field name="comment">
        <string>A low shell with a pincer out front; it scuttles to the left.</string>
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
        <int>117</int>
      </field>
      <field name="metadata">
        <object id="Metadata#1" type="com.sodaplay.soda.constructor2.model.Metadata">
          <field name="pairs">
            <list class="java.util.Vector" />
          </field>
        </object>
      </field>
      <field name="name">
        <string>Crab Scuttler</string>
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
              <double>76.0</double>
            </field>
            <field name="y">
              <double>22.0</double>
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
              <double>104.0</double>
            </field>
            <field name="y">
              <double>22.0</double>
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
              <double>132.0</double>
            </field>
            <field name="y">
              <double>22.0</double>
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
              <double>160.0</double>
            </field>
            <field name="y">
              <double>22.0</double>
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
              <double>188.0</double>
            </field>
            <field name="y">
              <double>22.0</double>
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
              <double>216.0</double>
            </field>
            <field name="y">
              <double>22.0</double>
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
              <double>244.0</double>
            </field>
            <field name="y">
              <double>22.0</double>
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
              <double>272.0</double>
            </field>
            <field name="y">
              <double>22.0</double>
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
              <double>76.0</double>
            </field>
            <field name="y">
              <double>38.828</double>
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
              <double>104.0</double>
            </field>
            <field name="y">
              <double>51.445</double>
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
              <double>132.0</double>
            </field>
            <field name="y">
              <double>61.101</double>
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
              <double>160.0</double>
            </field>
            <field name="y">
              <double>66.327</double>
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
              <double>188.0</double>
            </field>
            <field name="y">
              <double>66.327</double>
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
              <double>216.0</double>
            </field>
            <field name="y">
              <double>61.101</double>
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
              <double>244.0</double>
            </field>
            <field name="y">
              <double>51.445</double>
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
              <double>272.0</double>
            </field>
            <field name="y">
              <double>38.828</double>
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
              <double>62.0</double>
            </field>
            <field name="y">
              <double>36.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>46.0</double>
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
              <double>50.0</double>
            </field>
            <field name="y">
              <double>24.0</double>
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
              <double>90.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>146.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>202.0</double>
            </field>
            <field name="y">
              <double>0.0</double>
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
              <double>258.0</double>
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
              <double>28.0</double>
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
              <double>16.828000000000003</double>
            </field>
          </object>
          <object id="Spring#3" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>40.63259805870159</double>
            </field>
          </object>
          <object id="Spring#4" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>32.66774531552492</double>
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
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#6" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>29.445</double>
            </field>
          </object>
          <object id="Spring#7" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>48.09249630659652</double>
            </field>
          </object>
          <object id="Spring#8" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>40.63259805870159</double>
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
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#10" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>39.101</double>
            </field>
          </object>
          <object id="Spring#11" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>52.42979047259296</double>
            </field>
          </object>
          <object id="Spring#12" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>48.09249630659652</double>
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
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#14" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>44.327</double>
            </field>
          </object>
          <object id="Spring#15" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>52.42979047259296</double>
            </field>
          </object>
          <object id="Spring#16" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>52.42979047259296</double>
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
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#18" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>44.327</double>
            </field>
          </object>
          <object id="Spring#19" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>48.09249630659652</double>
            </field>
          </object>
          <object id="Spring#20" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>52.42979047259296</double>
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
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#22" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>39.101</double>
            </field>
          </object>
          <object id="Spring#23" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>40.63259805870159</double>
            </field>
          </object>
          <object id="Spring#24" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>48.09249630659652</double>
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
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#26" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>29.445</double>
            </field>
          </object>
          <object id="Spring#27" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>32.66774531552492</double>
            </field>
          </object>
          <object id="Spring#28" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>40.63259805870159</double>
            </field>
          </object>
          <object id="Spring#29" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>16.828000000000003</double>
            </field>
          </object>
          <object id="Spring#30" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#9" />
            </field>
            <field name="b">
              <ref refid="Mass#10" />
            </field>
            <field name="restLength">
              <double>30.711377191523013</double>
            </field>
          </object>
          <object id="Spring#31" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#10" />
            </field>
            <field name="b">
              <ref refid="Mass#11" />
            </field>
            <field name="restLength">
              <double>29.618209534001206</double>
            </field>
          </object>
          <object id="Spring#32" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#11" />
            </field>
            <field name="b">
              <ref refid="Mass#12" />
            </field>
            <field name="restLength">
              <double>28.483522886047645</double>
            </field>
          </object>
          <object id="Spring#33" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#12" />
            </field>
            <field name="b">
              <ref refid="Mass#13" />
            </field>
            <field name="restLength">
              <double>28.0</double>
            </field>
          </object>
          <object id="Spring#34" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#13" />
            </field>
            <field name="b">
              <ref refid="Mass#14" />
            </field>
            <field name="restLength">
              <double>28.483522886047645</double>
            </field>
          </object>
          <object id="Spring#35" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#14" />
            </field>
            <field name="b">
              <ref refid="Mass#15" />
            </field>
            <field name="restLength">
              <double>29.618209534001206</double>
            </field>
          </object>
          <object id="Spring#36" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#15" />
            </field>
            <field name="b">
              <ref refid="Mass#16" />
            </field>
            <field name="restLength">
              <double>30.711377191523013</double>
            </field>
          </object>
          <object id="Spring#37" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#1" />
            </field>
            <field name="restLength">
              <double>19.79898987322333</double>
            </field>
          </object>
          <object id="Spring#38" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#9" />
            </field>
            <field name="restLength">
              <double>14.282772279918209</double>
            </field>
          </object>
          <object id="Spring#39" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#17" />
            </field>
            <field name="b">
              <ref refid="Mass#2" />
            </field>
            <field name="restLength">
              <double>44.27188724235731</double>
            </field>
          </object>
          <object id="Spring#40" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>15.620499351813308</double>
            </field>
          </object>
          <object id="Spring#41" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#18" />
            </field>
            <field name="b">
              <ref refid="Mass#1" />
            </field>
            <field name="restLength">
              <double>35.38361202590826</double>
            </field>
          </object>
          <object id="Spring#42" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#17" />
            </field>
            <field name="restLength">
              <double>16.97056274847714</double>
            </field>
          </object>
          <object id="Spring#43" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a">
              <ref refid="Mass#19" />
            </field>
            <field name="b">
              <ref refid="Mass#1" />
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
            </field>
          </object>
          <object id="Muscle#1" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#1" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
            </field>
          </object>
          <object id="Muscle#2" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#2" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#20" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
            </field>
          </object>
          <object id="Muscle#3" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#3" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
            </field>
          </object>
          <object id="Muscle#4" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#4" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#21" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
            </field>
          </object>
          <object id="Muscle#5" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#5" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="phase">
              <double>0.0</double>
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
            </field>
          </object>
          <object id="Muscle#6" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#6" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#22" />
            </field>
            <field name="phase">
              <double>0.25</double>
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
            </field>
          </object>
          <object id="Muscle#7" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#7" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="phase">
              <double>0.5</double>
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
            </field>
          </object>
          <object id="Muscle#8" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a">
              <ref refid="Mass#8" />
            </field>
            <field name="amplitude">
              <double>0.5</double>
            </field>
            <field name="b">
              <ref refid="Mass#23" />
            </field>
            <field name="phase">
              <double>0.75</double>
            </field>
            <field name="restLength">
              <double>26.076809620810597</double>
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
            <double>0.8</double>
          </field>
          <field name="direction">
            <string>forward</string>
          </field>
          <field name="phase">
            <double>0.0</double>
          </field>
          <field name="speed">
            <double>0.006</double>
          </field>
        </object>
      </field>
      <field name="width">
        <int>322</int>
      </field>
    </object>
  </field>
</object>
