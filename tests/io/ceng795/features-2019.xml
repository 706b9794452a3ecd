<!-- The 2019 form of the CENG795 format: a left-handed camera with an
     off-centre NearPlane, 0-based indices with an offset, a Triangle, the
     homework-1 glass, the 2019 <Texture> and a background image. For
     tests/io/xml_scene_test.cpp: not a picture. -->
<Scene>
    <BackgroundTexture>tiny.ppm</BackgroundTexture>
    <ZeroBasedIndexing>true</ZeroBasedIndexing>
    <Cameras>
        <Camera id="1" handedness="left">
            <Position>0 0 0</Position>
            <Gaze>0 0 -2</Gaze>
            <Up>0 1 0</Up>
            <NearPlane>-1 3 -2 2</NearPlane>
            <NearDistance>2</NearDistance>
            <ImageResolution>200 100</ImageResolution>
            <ImageName>old.png</ImageName>
        </Camera>
    </Cameras>
    <Lights>
        <AmbientLight>10 10 10</AmbientLight>
        <PointLight id="1">
            <Position>0 5 0</Position>
            <Intensity>1000 1000 1000</Intensity>
        </PointLight>
    </Lights>
    <Materials>
        <Material id="1">
            <AmbientReflectance>1 1 1</AmbientReflectance>
            <DiffuseReflectance>0.2 0.2 0.2</DiffuseReflectance>
            <Transparency>0.8 0.8 0.8</Transparency>
            <RefractionIndex>1.33</RefractionIndex>
        </Material>
    </Materials>
    <VertexData>
        9 9 9
        0 0 -5
        1 0 -5
        0 1 -5
    </VertexData>
    <Textures>
        <Texture id="1">
            <ImageName>tiny.ppm</ImageName>
            <Interpolation>bilinear</Interpolation>
            <DecalMode>blend_kd</DecalMode>
            <Appearance>clamp</Appearance>
            <Normalizer>255</Normalizer>
        </Texture>
        <Texture id="2" bumpmap="true" bumpmapMultiplier="3">
            <ImageName>perlin</ImageName>
            <ScalingFactor>2</ScalingFactor>
            <Appearance>patch</Appearance>
        </Texture>
    </Textures>
    <Objects>
        <Triangle id="1">
            <Material>1</Material>
            <Textures>1 2</Textures>
            <Indices>0 1 2</Indices>
        </Triangle>
        <Mesh id="1">
            <Material>1</Material>
            <Faces vertexOffset="1">0 1 2</Faces>
        </Mesh>
    </Objects>
</Scene>
