# Domain dialogue tree of international travel: asked after the general tree, for models
# whose `domain` is travel.  Each question applies once the model has the states it asks
# about.  Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: travel
domain: travel
description: Questions about entry rules, health rules, medicines, baggage rules, advisories and lost documents.
questions:
  - id: travel_entry_rules
    trigger: always
    applies_if: {states: [traveller]}
    text: What does the destination require of the traveller's documents at the border?
  - id: travel_health_rules
    trigger: always
    applies_if: {states: [visa_required]}
    text: Does the destination have health requirements for entry?
  - id: travel_medicines
    trigger: always
    applies_if: {states: [yellow_fever_required]}
    text: Can the traveller's own medicines get them into trouble abroad?
  - id: travel_baggage
    trigger: always
    applies_if: {states: [restricted_medication]}
    text: What must not go into the checked bag?
  - id: travel_advisories
    trigger: always
    applies_if: {states: [lithium_in_checked_bag]}
    text: Is the destination safe to travel to at all right now?
  - id: travel_documents_abroad
    trigger: always
    applies_if: {states: [lithium_in_checked_bag]}
    text: What if the traveller loses their documents while abroad?
