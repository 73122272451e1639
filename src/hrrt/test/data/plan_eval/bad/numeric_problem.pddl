(define (problem n) (:domain door) (:objects a b - room)
  (:init (at a) (closed) (= (battery) 2)) (:goal (at b)))
