<!-- The 2021 form of the CENG795 format: a lookAt camera with depth of field,
     tone mapping and the path tracer; every light; the material and BRDF
     variants; transformations, instances, a PLY mesh, light objects and
     textures. For tests/io/xml_scene_test.cpp: not a picture. -->
<Scene>
    <MaxRecursionDepth>4</MaxRecursionDepth>
    <BackgroundColor>1 2 3</BackgroundColor>
    <ShadowRayEpsilon>0.01</ShadowRayEpsilon>
    <Cameras>
        <Camera id="1" type="lookAt">
            <Position>0 0 10</Position>
            <GazePoint>0 0 0</GazePoint>
            <Up>0 1 0</Up>
            <FovY>60</FovY>
            <NearDistance>1</NearDistance>
            <ImageResolution>320 240</ImageResolution>
            <ImageName>features.exr</ImageName>
            <NumSamples>16</NumSamples>
            <FocusDistance>10</FocusDistance>
            <ApertureSize>0.5</ApertureSize>
            <Tonemap>
                <TMO>Photographic</TMO>
                <TMOOptions>0.18 1</TMOOptions>
                <Saturation>1.0</Saturation>
                <Gamma>2.2</Gamma>
            </Tonemap>
            <Renderer>PathTracing</Renderer>
            <RendererParams>NextEventEstimation ImportanceSampling</RendererParams>
        </Camera>
    </Cameras>
    <Lights>
        <AmbientLight>5 5 5</AmbientLight>
        <PointLight id="1">
            <Position>1 2 3</Position>
            <Intensity>100 200 300</Intensity>
        </PointLight>
        <AreaLight id="1">
            <Position>0 5 0</Position>
            <Normal>0 -2 0</Normal>
            <Size>2</Size>
            <Radiance>10 10 10</Radiance>
        </AreaLight>
        <DirectionalLight id="1">
            <Direction>0 0 -3</Direction>
            <Radiance>1 2 3</Radiance>
        </DirectionalLight>
        <SpotLight id="1">
            <Position>0 4 0</Position>
            <Direction>0 -1 0</Direction>
            <Intensity>500 500 500</Intensity>
            <CoverageAngle>60</CoverageAngle>
            <FalloffAngle>30</FalloffAngle>
        </SpotLight>
        <SphericalDirectionalLight id="1">
            <ImageId>1</ImageId>
        </SphericalDirectionalLight>
    </Lights>
    <BRDFs>
        <OriginalBlinnPhong id="1">
            <Exponent>50</Exponent>
        </OriginalBlinnPhong>
        <ModifiedPhong id="2" normalized="true">
            <Exponent>30</Exponent>
        </ModifiedPhong>
        <TorranceSparrow id="3" kdfresnel="true">
            <Exponent>98</Exponent>
            <RefractiveIndex>1.5</RefractiveIndex>
        </TorranceSparrow>
    </BRDFs>
    <Materials>
        <Material id="1" BRDF="1">
            <AmbientReflectance>0.1 0.1 0.1</AmbientReflectance>
            <DiffuseReflectance>0.5 0.4 0.3</DiffuseReflectance>
            <SpecularReflectance>0.2 0.2 0.2</SpecularReflectance>
        </Material>
        <Material id="2" type="mirror">
            <MirrorReflectance>0.9 0.8 0.7</MirrorReflectance>
            <Roughness>0.1</Roughness>
        </Material>
        <Material id="3" type="dielectric">
            <RefractionIndex>1.5</RefractionIndex>
            <AbsorptionCoefficient>0.01 0.02 0.03</AbsorptionCoefficient>
        </Material>
        <Material id="4" type="conductor">
            <MirrorReflectance>1 1 1</MirrorReflectance>
            <RefractionIndex>0.37</RefractionIndex>
            <AbsorptionIndex>2.82</AbsorptionIndex>
        </Material>
        <Material id="5" BRDF="2" degamma="true">
            <DiffuseReflectance>0.5 0.5 0.5</DiffuseReflectance>
        </Material>
        <Material id="6" BRDF="3">
            <DiffuseReflectance>0.2 0.2 0.2</DiffuseReflectance>
        </Material>
    </Materials>
    <Transformations>
        <Translation id="1">1 2 3</Translation>
        <Scaling id="1">2 2 2</Scaling>
        <Rotation id="1">90 0 0 1</Rotation>
        <Composite id="1">1 0 0 5  0 1 0 0  0 0 1 0  0 0 0 1</Composite>
    </Transformations>
    <VertexData>
        0 0 0
        1 0 0
        0 1 0
        0 0 1
    </VertexData>
    <TexCoordData>
        0 0
        1 0
        0 1
        1 1
    </TexCoordData>
    <Textures>
        <Images>
            <Image id="1">tiny.ppm</Image>
        </Images>
        <TextureMap id="1" type="image">
            <ImageId>1</ImageId>
            <DecalMode>replace_kd</DecalMode>
            <Interpolation>nearest</Interpolation>
        </TextureMap>
        <TextureMap id="2" type="perlin">
            <DecalMode>bump_normal</DecalMode>
            <NoiseConversion>linear</NoiseConversion>
            <NoiseScale>4</NoiseScale>
            <BumpFactor>0.5</BumpFactor>
        </TextureMap>
        <TextureMap id="3" type="checkerboard">
            <DecalMode>replace_kd</DecalMode>
            <BlackColor>0 0 0</BlackColor>
            <WhiteColor>1 1 1</WhiteColor>
            <Scale>3</Scale>
            <Offset>0</Offset>
        </TextureMap>
    </Textures>
    <Objects>
        <MeshInstance id="10" baseMeshId="1" resetTransform="true">
            <Material>2</Material>
            <Transformations>t1</Transformations>
        </MeshInstance>
        <Mesh id="1" shadingMode="smooth">
            <Material>1</Material>
            <Textures>1 2</Textures>
            <Transformations>s1 r1 t1</Transformations>
            <MotionBlur>0 1 0</MotionBlur>
            <Faces>
                1 2 3
                1 3 4
            </Faces>
        </Mesh>
        <MeshInstance id="11" baseMeshId="1">
            <Transformations>c1</Transformations>
        </MeshInstance>
        <Mesh id="2">
            <Material>3</Material>
            <Faces plyFile="tiny.ply"/>
        </Mesh>
        <Mesh id="3">
            <Material>4</Material>
            <Faces plyFile="tiny.ply"/>
        </Mesh>
        <LightMesh id="1">
            <Material>5</Material>
            <Radiance>7 8 9</Radiance>
            <Faces>1 2 3</Faces>
        </LightMesh>
        <LightSphere id="1">
            <Material>6</Material>
            <Radiance>1 1 1</Radiance>
            <Center>2</Center>
            <Radius>0.5</Radius>
        </LightSphere>
        <Sphere id="1">
            <Material>6</Material>
            <Textures>3</Textures>
            <Center>4</Center>
            <Radius>2</Radius>
            <Transformations>s1</Transformations>
        </Sphere>
    </Objects>
</Scene>
