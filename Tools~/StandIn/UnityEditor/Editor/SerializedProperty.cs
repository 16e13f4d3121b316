using System;
using System.Collections;
using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Emulation;
using Object = UnityEngine.Object;

namespace UnityEditor
{
    // One serialized value inside a SerializedObject's copy. A value read as the wrong kind logs Unity's error
    // ("type is not a supported int value") and gives the default, as in Unity.
    public class SerializedProperty : IDisposable
    {
        readonly SerializedObject m_Owner;
        readonly string m_Path;
        readonly Type m_Type;
        readonly Func<object> m_Get;
        readonly Action<object> m_Set;

        internal SerializedProperty(SerializedObject owner, string path, Type type, Func<object> get, Action<object> set)
        {
            m_Owner = owner;
            m_Path = path;
            m_Type = type;
            m_Get = get;
            m_Set = set;
        }

        bool IsArray => m_Type.IsArray || m_Type.IsGenericType && m_Type.GetGenericTypeDefinition() == typeof(List<>);
        Type ElementType => m_Type.IsArray ? m_Type.GetElementType() : m_Type.GetGenericArguments()[0];

        static bool IsInteger(Type t) => t.IsEnum || t == typeof(int) || t == typeof(long) || t == typeof(uint) || t == typeof(ulong)
            || t == typeof(short) || t == typeof(ushort) || t == typeof(byte) || t == typeof(sbyte) || t == typeof(char) || t == typeof(LayerMask);

        long ReadInteger(string kind)
        {
            if (!IsInteger(m_Type)) return Wrong(kind);
            object v = m_Get();
            if (v is LayerMask mask) return mask.value;
            return v == null ? 0 : Convert.ToInt64(v);
        }

        void WriteInteger(long value, string kind)
        {
            if (!IsInteger(m_Type))
            {
                Wrong(kind);
                return;
            }
            if (m_Type == typeof(LayerMask)) m_Set((LayerMask)(int)value);
            else if (m_Type.IsEnum) m_Set(Enum.ToObject(m_Type, value));
            else m_Set(Convert.ChangeType(unchecked(m_Type == typeof(uint) ? (object)(uint)value : m_Type == typeof(ulong) ? (ulong)value : (object)value), m_Type));
        }

        static long Wrong(string kind)
        {
            Debug.LogError("type is not a supported " + kind + " value");
            return 0;
        }

        public int intValue { get => unchecked((int)ReadInteger("int")); set => WriteInteger(value, "int"); }
        public long longValue { get => ReadInteger("long"); set => WriteInteger(value, "long"); }

        public string stringValue
        {
            get
            {
                if (m_Type == typeof(string)) return (string)m_Get() ?? "";
                Wrong("string");
                return "";
            }
            set
            {
                if (m_Type == typeof(string)) m_Set(value ?? "");
                else Wrong("string");
            }
        }

        public Vector2 vector2Value
        {
            get
            {
                if (m_Type == typeof(Vector2)) return (Vector2)m_Get();
                Wrong("vector2");
                return default;
            }
            set
            {
                if (m_Type == typeof(Vector2)) m_Set(value);
                else Wrong("vector2");
            }
        }

        // Unity refuses an object of the wrong type (the field keeps its value).
        public Object objectReferenceValue
        {
            get
            {
                if (typeof(Object).IsAssignableFrom(m_Type)) return m_Get() as Object;
                Wrong("objectReference");
                return null;
            }
            set
            {
                if (!typeof(Object).IsAssignableFrom(m_Type)) Wrong("objectReference");
                else if (value == null) m_Set(null);
                else if (m_Type.IsInstanceOfType(value)) m_Set(value);
            }
        }

        // Growing the array duplicates its last element (what Unity's inspector and arraySize++ do); shrinking
        // drops the tail.
        public int arraySize
        {
            get
            {
                if (!IsArray) return (int)Wrong("array");
                return (m_Get() as IList)?.Count ?? 0;
            }
            set
            {
                if (!IsArray)
                {
                    Wrong("array");
                    return;
                }
                var items = new List<object>();
                if (m_Get() is IList old) foreach (object item in old) items.Add(item);
                int size = Math.Max(0, value);
                if (items.Count > size) items.RemoveRange(size, items.Count - size);
                while (items.Count < size) items.Add(items.Count > 0 ? Cloning.CopyValue(items[items.Count - 1], ElementType, null) : Default(ElementType));
                IList resized;
                if (m_Type.IsArray)
                {
                    Array array = Array.CreateInstance(ElementType, items.Count);
                    for (int i = 0; i < items.Count; i++) array.SetValue(items[i], i);
                    resized = array;
                }
                else
                {
                    resized = (IList)Activator.CreateInstance(m_Type);
                    foreach (object item in items) resized.Add(item);
                }
                m_Set(resized);
            }
        }

        static object Default(Type t)
        {
            if (t == typeof(string)) return "";
            if (t.IsValueType) return Activator.CreateInstance(t);
            if (typeof(Object).IsAssignableFrom(t)) return null;
            return t.GetConstructor(Type.EmptyTypes) != null ? Activator.CreateInstance(t) : null;
        }

        // Null past the end, or when this is no array.
        public SerializedProperty GetArrayElementAtIndex(int index)
        {
            if (!IsArray || index < 0 || index >= arraySize) return null;
            Type element = ElementType;
            return new SerializedProperty(m_Owner, m_Path + ".Array.data[" + index + "]", element,
                () => ((IList)m_Get())[index],
                v =>
                {
                    var list = (IList)m_Get();
                    list[index] = v;
                    m_Set(list);
                });
        }

        internal SerializedProperty ArraySizeProperty()
        {
            if (!IsArray) return null;
            return new SerializedProperty(m_Owner, m_Path + ".Array.size", typeof(int), () => arraySize, v => arraySize = (int)v);
        }

        // A field of a serializable class or struct held by this property.
        internal SerializedProperty Relative(string name)
        {
            System.Reflection.FieldInfo field = SerializedObject.FindField(m_Type, name);
            if (field == null || typeof(Object).IsAssignableFrom(m_Type)) return null;
            return new SerializedProperty(m_Owner, m_Path + "." + name, field.FieldType,
                () => m_Get() is object holder ? field.GetValue(holder) : null,
                v =>
                {
                    object holder = m_Get();
                    if (holder == null) return;
                    field.SetValue(holder, v);
                    m_Set(holder);
                });
        }

        public void Dispose() { }
    }
}
