<!-- sumo-gui view settings for ehubsim runs: hubs (POIs) drawn large, labelled with their stock
     (the label is the POI's type, which the plugin rewrites every series interval). -->
<viewsettings>
    <scheme name="ehubsim">
        <pois poi_exaggeration="2.00" poi_constantSize="0" poiType_show="1" poiType_size="40.00"
              poiType_color="0,60,120" poiType_constantSize="1"/>
    </scheme>
</viewsettings>
