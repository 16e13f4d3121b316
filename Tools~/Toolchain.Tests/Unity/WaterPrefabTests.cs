using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using Microsoft.CodeAnalysis.CSharp.Syntax;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;
using SailingPlus.ARWater.Editor;

namespace SailingPlus.ARWater.Tools.Tests.Unity
{
    // Prefabs/ARWater.prefab is what GameObject > Sailing+ > AR Water builds. The menu's code is the one
    // description of that setup: this test reads Editor/ARWaterMenu.cs (its `new GameObject(name, typeof(...))`
    // calls, the parents it aligns them to and the materials it assigns) and Editor/ARWaterAssets.cs (where those
    // materials come from), and checks the prefab against them. Tests/EditMode/Unity/MenuTests.cs compares the
    // two objects in Unity.
    public class WaterPrefabTests
    {
        // Unity's class IDs for the built-in components the menu adds.
        static readonly Dictionary<int, string> s_BuiltinComponents = new Dictionary<int, string> { [4] = "Transform", [33] = "MeshFilter", [23] = "MeshRenderer" };

        sealed class MenuObject
        {
            public string Variable, Name, Parent, MaterialMethod;
            public List<string> Components = new List<string>();
        }

        static SyntaxNode Parse(string repoPath) => CSharpSyntaxTree.ParseText(File.ReadAllText(AssetGuids.Full(repoPath))).GetRoot();

        static List<MenuObject> MenuObjects()
        {
            SyntaxNode create = Parse("Editor/ARWaterMenu.cs").DescendantNodes().OfType<MethodDeclarationSyntax>().Single(m => m.Identifier.Text == "Create");
            var objects = new List<MenuObject>();
            foreach (ObjectCreationExpressionSyntax creation in create.DescendantNodes().OfType<ObjectCreationExpressionSyntax>()
                .Where(c => c.Type.ToString() == "GameObject"))
            {
                var args = creation.ArgumentList.Arguments;
                var o = new MenuObject
                {
                    Variable = creation.Ancestors().OfType<VariableDeclaratorSyntax>().First().Identifier.Text,
                    Name = ((LiteralExpressionSyntax)args[0].Expression).Token.ValueText,
                };
                o.Components.Add("Transform");
                o.Components.AddRange(args.Skip(1).Select(a => ((TypeOfExpressionSyntax)a.Expression).Type.ToString()));
                objects.Add(o);
            }
            foreach (InvocationExpressionSyntax call in create.DescendantNodes().OfType<InvocationExpressionSyntax>())
            {
                string callee = call.Expression.ToString();
                if (callee == "GameObjectUtility.SetParentAndAlign")
                {
                    MenuObject child = objects.Single(o => o.Variable == call.ArgumentList.Arguments[0].ToString());
                    child.Parent = call.ArgumentList.Arguments[1].ToString();
                }
            }
            foreach (AssignmentExpressionSyntax assignment in create.DescendantNodes().OfType<AssignmentExpressionSyntax>())
            {
                string left = assignment.Left.ToString();
                if (!left.EndsWith(".GetComponent<MeshRenderer>().sharedMaterial", StringComparison.Ordinal)) continue;
                string variable = left.Substring(0, left.IndexOf('.'));
                string right = assignment.Right.ToString();
                Assert.That(right, Does.StartWith("ARWaterAssets.").And.EndWith("()"), right);
                objects.Single(o => o.Variable == variable).MaterialMethod = right.Substring("ARWaterAssets.".Length, right.Length - "ARWaterAssets.".Length - 2);
            }
            return objects;
        }

        // ARWaterAssets' material method -> the package material it copies (its const path, evaluated).
        static string PresetOf(string method)
        {
            SyntaxNode root = Parse("Editor/ARWaterAssets.cs");
            var consts = new Dictionary<string, ExpressionSyntax>();
            foreach (FieldDeclarationSyntax f in root.DescendantNodes().OfType<FieldDeclarationSyntax>().Where(f => f.Modifiers.Any(m => m.Text == "const")))
                foreach (VariableDeclaratorSyntax v in f.Declaration.Variables) consts[v.Identifier.Text] = v.Initializer.Value;
            string Eval(ExpressionSyntax e) => e switch
            {
                LiteralExpressionSyntax l => l.Token.ValueText,
                IdentifierNameSyntax id => Eval(consts[id.Identifier.Text]),
                BinaryExpressionSyntax b when b.IsKind(SyntaxKind.AddExpression) => Eval(b.Left) + Eval(b.Right),
                _ => throw new AssertionException("cannot evaluate " + e),
            };
            MethodDeclarationSyntax m = root.DescendantNodes().OfType<MethodDeclarationSyntax>().Single(d => d.Identifier.Text == method);
            var call = (InvocationExpressionSyntax)m.ExpressionBody.Expression;
            Assert.That(call.Expression.ToString(), Is.EqualTo("LoadOrCreate"));
            string path = Eval(call.ArgumentList.Arguments[1].Expression);
            const string prefix = "Packages/com.sailingplus.arwater/";
            Assert.That(path, Does.StartWith(prefix));
            return path.Substring(prefix.Length);
        }

        static Dictionary<string, string> s_ScriptNames;

        static string ComponentName(UnityYamlObject component)
        {
            if (component.TypeName != "MonoBehaviour") return s_BuiltinComponents[component.ClassId];
            if (s_ScriptNames == null)
            {
                s_ScriptNames = new Dictionary<string, string>();
                foreach (string meta in Directory.EnumerateFiles(AssetGuids.Full("Runtime"), "*.cs.meta", SearchOption.AllDirectories))
                {
                    string cs = Path.GetRelativePath(RepoPaths.Root, meta.Substring(0, meta.Length - ".meta".Length)).Replace('\\', '/');
                    s_ScriptNames[AssetGuids.Of(cs)] = Path.GetFileNameWithoutExtension(cs);
                }
            }
            return s_ScriptNames[component["m_Script"].Guid];
        }

        [Test]
        public void ThePrefabHasTheMenusObjectsComponentsAndParents()
        {
            List<MenuObject> menu = MenuObjects();
            Assert.That(menu.Select(o => o.Name), Is.EqualTo(new[] { "AR Water", "Caustics", "Background Plane" }), "what the menu creates");
            UnityYamlFile prefab = AssetGuids.Load(AssetGuids.WaterPrefab);
            List<UnityYamlObject> gameObjects = prefab.OfType("GameObject").ToList();
            Assert.That(gameObjects.Select(g => g["m_Name"].Text), Is.EquivalentTo(menu.Select(o => o.Name)));

            foreach (MenuObject o in menu)
            {
                UnityYamlObject go = gameObjects.Single(g => g["m_Name"].Text == o.Name);
                List<UnityYamlObject> components = go["m_Component"].Items.Select(c => prefab[c["component"].FileId]).ToList();
                Assert.That(components.Select(ComponentName), Is.EqualTo(o.Components), o.Name);
                Assert.That(components.Select(c => c["m_GameObject"].FileId), Is.All.EqualTo(go.FileId));

                UnityYamlObject transform = components[0];
                long father = transform["m_Father"].FileId;
                if (o.Parent == "parent")
                {
                    Assert.That(father, Is.EqualTo(0), o.Name + " is the prefab root");
                }
                else
                {
                    string parentName = menu.Single(p => p.Variable == o.Parent).Name;
                    Assert.That(prefab[prefab[father]["m_GameObject"].FileId]["m_Name"].Text, Is.EqualTo(parentName), o.Name);
                    Assert.That(prefab[father]["m_Children"].Items.Select(c => c.FileId), Does.Contain(transform.FileId));
                }

                // The menu's material, a copy of this package material; the prefab uses the package material itself.
                Assert.That(o.MaterialMethod, Is.Not.Null, o.Name + " gets a material");
                UnityYamlObject renderer = components.Single(c => c.ClassId == 23);
                YamlNode material = renderer["m_Materials"].Items.Single();
                Assert.That(material.Guid, Is.EqualTo(AssetGuids.Of(PresetOf(o.MaterialMethod))), o.Name);
                Assert.That(material.FileId, Is.EqualTo(2100000));
            }
        }

        [Test]
        public void ThePrefabHasTheMenusLayersAndPoses()
        {
            UnityYamlFile prefab = AssetGuids.Load(AssetGuids.WaterPrefab);
            UnityYamlObject Object(string name) => prefab.OfType("GameObject").Single(g => g["m_Name"].Text == name);
            UnityYamlObject TransformOf(UnityYamlObject go) => prefab[go["m_Component"].Items[0]["component"].FileId];
            UnityYamlObject ComponentOf(UnityYamlObject go, string script) => go["m_Component"].Items.Select(c => prefab[c["component"].FileId])
                .Single(c => c.TypeName == "MonoBehaviour" && ComponentName(c) == script);

            // The menu puts the water on Unity's built-in layer 4 "Water" (the children take it from the root) and
            // the background plane on the checker's layer; in a new project the checker's fix names layer 8.
            SyntaxNode menu = Parse("Editor/ARWaterMenu.cs");
            VariableDeclaratorSyntax waterLayer = menu.DescendantNodes().OfType<VariableDeclaratorSyntax>().Single(v => v.Identifier.Text == "WaterLayerName");
            Assert.That(((LiteralExpressionSyntax)waterLayer.Initializer.Value).Token.ValueText, Is.EqualTo("Water"));
            Assert.That(menu.ToString(), Does.Contain("root.layer = waterLayer;"));
            Assert.That(Object("AR Water")["m_Layer"].Int, Is.EqualTo(4));
            Assert.That(Object("Caustics")["m_Layer"].Int, Is.EqualTo(4));
            var newProject = new string[32];
            new[] { "Default", "TransparentFX", "Ignore Raycast", "", "Water", "UI", "", "" }.CopyTo(newProject, 0);
            Assert.That(Object("Background Plane")["m_Layer"].Int, Is.EqualTo(LayerSlots.Choose(newProject, LayerSlots.BackgroundLayerName)).And.EqualTo(8));

            // The menu's child poses: the caustics just under the water (CausticsPlacement, not the lookup's depth),
            // the background plane where its orbit starts.
            UnityYamlObject caustics = TransformOf(Object("Caustics"));
            Assert.That(menu.ToString(), Does.Contain("new Vector3(0f, -CausticsPlacement.SurfaceOffset, 0f)"));
            Assert.That(caustics["m_LocalPosition"].ToString(), Is.EqualTo("{x: 0, y: " + (-CausticsPlacement.SurfaceOffset).ToString(System.Globalization.CultureInfo.InvariantCulture) + ", z: 0}"));
            UnityYamlObject reflection = ComponentOf(Object("AR Water"), "PlanarReflection");
            YamlNode background = TransformOf(Object("Background Plane"))["m_LocalPosition"];
            Assert.That(background["x"].Float, Is.EqualTo(0f));
            Assert.That(background["y"].Float, Is.EqualTo(reflection["_backgroundHeight"].Float));
            Assert.That(background["z"].Float, Is.EqualTo(reflection["_backgroundRadius"].Float));
            foreach (UnityYamlObject t in prefab.OfType("Transform"))
            {
                Assert.That(t["m_LocalRotation"].ToString(), Is.EqualTo("{x: 0, y: 0, z: 0, w: 1}"));
                Assert.That(t["m_LocalScale"].ToString(), Is.EqualTo("{x: 1, y: 1, z: 1}"));
            }
            Assert.That(TransformOf(Object("AR Water"))["m_LocalPosition"].ToString(), Is.EqualTo("{x: 0, y: 0, z: 0}"));

            // Edit Mode preview meshes: the menu's unit quads are assets of the user's project, so the prefab shows
            // the background plane with Unity's built-in Quad (the same vertical unit quad) and leaves the water and
            // caustics meshes to the components, which build them in Play Mode.
            YamlNode quad = prefab.OfType("MeshFilter").Single(f => f["m_GameObject"].FileId == Object("Background Plane").FileId)["m_Mesh"];
            Assert.That((quad.FileId, quad.Guid), Is.EqualTo((10210L, "0000000000000000e000000000000000")));
            foreach (string name in new[] { "AR Water", "Caustics" })
                Assert.That(prefab.OfType("MeshFilter").Single(f => f["m_GameObject"].FileId == Object(name).FileId)["m_Mesh"].IsNullReference, Is.True, name);
        }

        [Test]
        public void ThePrefabsComponentsHoldTheirDefaults()
        {
            // The fields the prefab writes, by their serialized names, with the values of the *_Properties.cs
            // initialisers: a renamed field would leave the prefab's value unread (Unity ignores unknown keys).
            UnityYamlFile prefab = AssetGuids.Load(AssetGuids.WaterPrefab);
            foreach (UnityYamlObject mono in prefab.OfType("MonoBehaviour"))
            {
                string name = ComponentName(mono);
                string properties = Directory.EnumerateFiles(AssetGuids.Full("Runtime"), name + "_Properties.cs", SearchOption.AllDirectories).Single();
                SyntaxNode root = CSharpSyntaxTree.ParseText(File.ReadAllText(properties)).GetRoot();
                var fields = root.DescendantNodes().OfType<FieldDeclarationSyntax>()
                    .Where(f => f.AttributeLists.SelectMany(a => a.Attributes).Any(a => a.Name.ToString() == "SerializeField"))
                    .SelectMany(f => f.Declaration.Variables.Select(v => (name: v.Identifier.Text, init: v.Initializer?.Value.ToString(), type: f.Declaration.Type.ToString())))
                    .ToList();
                List<string> written = mono.Body.Keys.Where(k => k.StartsWith("_", StringComparison.Ordinal)).ToList();
                Assert.That(written, Is.EqualTo(fields.Select(f => f.name)), name + ": every serialized field, in declaration order");
                foreach (var f in fields)
                {
                    YamlNode value = mono[f.name];
                    string expected = f.init switch
                    {
                        "null" or "default" => "{fileID: 0}",
                        "true" => "1",
                        "false" => "0",
                        "~0" => "{serializedVersion: 2, m_Bits: 4294967295}",
                        _ when f.init.StartsWith("new Vector2(", StringComparison.Ordinal) => VectorText(f.init),
                        _ when f.init.Contains('.') && char.IsUpper(f.init[0]) => EnumValue(f.init),
                        _ => f.init.TrimEnd('f'),
                    };
                    // The menu and the prefab point the water at the package's variant collection (ARWaterAssets.ShaderVariants).
                    if (name == "WaterSurface" && f.name == "_shaderVariants")
                        expected = "{fileID: 20000000, guid: " + ShaderVariantsGuid() + ", type: 2}";
                    string actual = value.IsMap && value.Has("m_Bits") ? "{serializedVersion: " + value["serializedVersion"] + ", m_Bits: " + value["m_Bits"] + "}" : value.ToString();
                    Assert.That(actual, Is.EqualTo(expected), name + "." + f.name);
                }
            }
        }

        static string ShaderVariantsGuid()
        {
            string meta = File.ReadAllText(AssetGuids.Full(SailingPlus.ARWater.Tools.Shaders.VariantCollection.RelativePath + ".meta"));
            return System.Text.RegularExpressions.Regex.Match(meta, @"(?m)^guid: (\w+)").Groups[1].Value;
        }

        static string VectorText(string init)
        {
            string[] parts = init.Substring("new Vector2(".Length).TrimEnd(')').Split(',').Select(p => p.Trim().TrimEnd('f')).ToArray();
            return "{x: " + parts[0] + ", y: " + parts[1] + "}";
        }

        // WaterQuality.High, ReflectionMode.Planar, CausticsTarget.Water: the package's enums, compiled in.
        static string EnumValue(string init)
        {
            string[] parts = init.Split('.');
            Type type = parts[0] switch
            {
                "WaterQuality" => typeof(WaterQuality),
                "ReflectionMode" => typeof(ReflectionMode),
                "CausticsTarget" => typeof(CausticsTarget),
                _ => throw new AssertionException("unknown enum " + init),
            };
            return ((int)Enum.Parse(type, parts[1])).ToString(System.Globalization.CultureInfo.InvariantCulture);
        }
    }
}
