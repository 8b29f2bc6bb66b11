<!-- The LabLight plugin's proxies: the representation "Lab Surface" for polygonal,
     unstructured, structured and image data (each of ParaView's geometry representations
     extended with it, as Surface is), and the lab's terms on ParaView's lights. -->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="LabSurfaceRepresentation"
                         class="vtkLabSurfaceRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation>
        The surface lit by the lab's model (Blinn-Phong, attenuated point lights, each light's
        ambient and specular strengths): DiffuseColor or the coloured array is Kd,
        Specular x SpecularColor is Ks, SpecularPower is Ns (up to 1000).
      </Documentation>
      <IntVectorProperty name="LabShadingModel"
                         label="Lab Shading Model"
                         command="SetLabShadingModel"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Blinn-Phong" value="0"/>
          <Entry text="Phong" value="1"/>
        </EnumerationDomain>
        <Documentation>
          The specular term: Blinn-Phong's half vector (the lab's), or Phong's reflection
          vector, cut off where it turns more than 90 degrees from the eye.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LabColorSpace"
                         label="Lab Color Space"
                         command="SetLabColorSpace"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Linear" value="0"/>
          <Entry text="sRGB" value="1"/>
        </EnumerationDomain>
        <Documentation>
          Linear uses every colour as given (the lab's look); sRGB decodes the material's
          and the lights' colours from sRGB before lighting and encodes the result.
        </Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>Adds "Lab Surface" to this representation's types.</Documentation>
      <RepresentationType subproxy="LabSurfaceRepresentation" text="Lab Surface"/>
      <SubProxy>
        <Proxy name="LabSurfaceRepresentation" proxygroup="representations" proxyname="LabSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Lab Surface">
            <Property name="LabShadingModel"/>
            <Property name="LabColorSpace"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Lab Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds "Lab Surface" to this representation's types.</Documentation>
      <RepresentationType subproxy="LabSurfaceRepresentation" text="Lab Surface"/>
      <SubProxy>
        <Proxy name="LabSurfaceRepresentation" proxygroup="representations" proxyname="LabSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Lab Surface">
            <Property name="LabShadingModel"/>
            <Property name="LabColorSpace"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Lab Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="UniformGridRepresentation">
      <Documentation>Adds "Lab Surface" to this representation's types.</Documentation>
      <RepresentationType subproxy="LabSurfaceRepresentation" text="Lab Surface"/>
      <SubProxy>
        <Proxy name="LabSurfaceRepresentation" proxygroup="representations" proxyname="LabSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Lab Surface">
            <Property name="LabShadingModel"/>
            <Property name="LabColorSpace"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Lab Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="StructuredGridRepresentation">
      <Documentation>Adds "Lab Surface" to this representation's types.</Documentation>
      <RepresentationType subproxy="LabSurfaceRepresentation" text="Lab Surface"/>
      <SubProxy>
        <Proxy name="LabSurfaceRepresentation" proxygroup="representations" proxyname="LabSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Lab Surface">
            <Property name="LabShadingModel"/>
            <Property name="LabColorSpace"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Lab Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>

  <ProxyGroup name="additional_lights">
    <Extension name="Light">
      <Documentation>The lab's terms of a light: attenuation, ambient and specular strengths.</Documentation>
      <DoubleVectorProperty name="AttenuationValues"
                            label="Attenuation Values"
                            command="SetAttenuationValues"
                            number_of_elements="3"
                            default_values="1 0 0">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>
          A positional light's Kc, Kl and Kq: it fades as 1 / (Kc + Kl d + Kq d^2) over the
          distance d (the Ogre3D table in the README gives them by range); 1 0 0 does not fade.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Positional" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabAmbient"
                            label="Lab Ambient"
                            command="AMBIENT_STRENGTH"
                            si_class="vtkLabLightStrengthProperty"
                            number_of_elements="1"
                            default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The lab's ambient strength a of this light, in Lab Surface.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabSpecular"
                            label="Lab Specular"
                            command="SPECULAR_STRENGTH"
                            si_class="vtkLabLightStrengthProperty"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The lab's specular strength s of this light, in Lab Surface.</Documentation>
      </DoubleVectorProperty>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
