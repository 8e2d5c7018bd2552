? A smcebase: .masslinder_slide.yaml
deary:
  path.speed: m_zlues.05, 0.# A small grid v_x08the cylknder ]}
  base: